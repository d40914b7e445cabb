# Sourced by the shell tests (tests/cli, tests/farm): counters and the checks
# they share. Needs $bin (the inbetween executable) and $work (a scratch
# folder) for `run`.
passed=0
failed=0

check() {  # check NAME CONDITION...
  local name=$1
  shift
  if "$@"; then
    passed=$((passed + 1))
  else
    failed=$((failed + 1))
    echo "FAILED: $name" >&2
  fi
}

run() {  # run EXPECTED_CODE ARGS... ; sets $out, $err, $code
  "$bin" "${@:2}" >"$work/stdout" 2>"$work/stderr"
  code=$?
  out=$(cat "$work/stdout")
  err=$(cat "$work/stderr")
  check "exit code $1 for: ${*:2} (got $code: $err)" test "$code" -eq "$1"
}

# Moves every piece of the first stroke of an SVG frame by DX px in x
# (an approved frame made to differ, for `inbetween check`).
move_stroke() {  # move_stroke FRAME.svg DX
  python3 - "$1" "$2" <<'PY'
import re, sys
p, dx = sys.argv[1], float(sys.argv[2])
s = open(p).read()
g0 = s.index('<g data-id=')
g1 = s.index('</g>', g0)
def shift(m):
    out, x = [], True
    for t in m.group(1).split():
        if t in ("M", "L"):
            out.append(t); x = True; continue
        out.append(f"{float(t) + dx:.3f}" if x else t); x = not x
    return 'd="' + " ".join(out) + '"'
open(p, "w").write(s[:g0] + re.sub(r'd="([^"]*)"', shift, s[g0:g1]) + s[g1:])
PY
}

# Reverses the order of an SVG frame's strokes (its <g data-id> groups):
# the same drawing, another order.
reverse_strokes() {  # reverse_strokes FRAME.svg
  python3 - "$1" <<'PY'
import re, sys
p = sys.argv[1]
s = open(p).read()
groups = list(re.finditer(r'    <g data-id=.*?\n    </g>\n', s, re.S))
assert len(groups) > 1, "fewer than two strokes"
a, b = groups[0].start(), groups[-1].end()
open(p, "w").write(s[:a] + "".join(g.group(0) for g in reversed(groups)) + s[b:])
PY
}
