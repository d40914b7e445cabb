#include "app/output_options.h"

namespace ib {

bool enable_output_format(OutputOptions& output, const std::string& name) {
    if (name == "svg") output.svg = true;
    else if (name == "json") output.json = true;
    else if (name == "png") output.png = true;
    else if (name == "html") output.html = true;
    else return false;
    return true;
}

std::string use_frame_pattern(OutputOptions& output, const std::string& file, bool formats_given) {
    const Parsed<FrameNaming> naming = parse_frame_pattern(file);
    if (!naming) return naming.error().message;
    const std::string problem = file_prefix_problem(file);
    if (!problem.empty()) return problem;
    output.pattern = *naming;
    output.name = naming->shot_name();
    if (!formats_given && !naming->extension.empty()) {
        output.svg = output.json = output.png = false;
        enable_output_format(output, naming->extension);
    }
    return "";
}

FrameNaming frame_naming(const OutputOptions& output) {
    return output.pattern ? *output.pattern : FrameNaming::prefixed(output.name);
}

std::string file_prefix_problem(const std::string& name) {
    if (name.empty()) return "the file name prefix is empty";
    if (name == "." || name == "..") return "the file name prefix must not be \".\" or \"..\"";
    for (unsigned char c : name)
        if (c == '/' || c == '\\' || c < 0x20 || c == 0x7f)
            return "the file name prefix must be a plain name (no '/', '\\' or control characters)";
    return "";
}

}  // namespace ib
