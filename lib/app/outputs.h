// Turning a synthesized sequence into files: one SVG (and/or JSON, PNG) per
// frame, named NAME_NNNN.ext or by -o's pattern (app/frame_naming.h), the
// GIF and the contact sheet; files are staged as frames arrive and land all-or-nothing.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/flipbook.h"
#include "app/scene.h"
#include "app/sequence.h"
#include "io/atomic_file.h"

namespace ib {

// True when a frame shows a key in one of its layers.
bool shows_key(const FrameInfo& info);

// Receives each output file: (path, content).
using FileSink = std::function<void(const std::string& path, std::string&& content)>;

// A run's files made from its frames as they come, in frame order: a frame's
// SVG, JSON and PNG at once; the GIF and the contact sheet (a thumbnail per
// frame, keys in light grey, frames in black: paper Fig. 1) a frame at a time,
// handed on by finish(). PNG, GIF and sheet output open a GL context and
// the image module when this is made, so a missing driver fails before any
// synthesis (a Usage error).
class FrameFiles {
public:
    // The request's frames are written, through its GL context.
    FrameFiles(const Scene& scene, const RunRequest& request, FileSink sink);
    ~FrameFiles();
    FrameFiles(const FrameFiles&) = delete;
    FrameFiles& operator=(const FrameFiles&) = delete;

    void add(const OutputFrame& frame);  // frames outside the output range are skipped
    void finish();

private:
    struct Raster;
    const Scene& scene_;
    FrameSet frames_;  // the request's, within the scene's
    FileSink sink_;
    std::unique_ptr<Raster> raster_;
    Flipbook book_;  // --format html: the frames' SVG, written at finish()
};

// The files a run reads, identified once by device and inode (stat), so that
// checking an output against them costs one stat however many inputs there
// are (800 keys rerun over their old frames: 1.3 million stats before).
class InputFiles {
public:
    explicit InputFiles(const std::vector<std::string>& paths);
    // The input that `path` is (through any path or link), or null.
    const std::string* find(const std::string& path) const;
    // Throws a Usage error naming the input when `path` is one of them.
    void refuse(const std::string& path) const;

private:
    std::map<std::pair<unsigned long, unsigned long>, std::string> files_;  // (device, inode) -> path
};

// A run's output folder: files are staged (temporaries beside their names)
// as they come and land together at commit(); without commit() (a failure),
// none does and the folder keeps what it held (one this run made is removed).
// An Output error names the file; a file that is one of `inputs` (through any
// path or link) is a Usage error before it is staged.
class OutputFolder {
public:
    OutputFolder(std::string directory, std::vector<std::string> inputs);
    ~OutputFolder();
    OutputFolder(const OutputFolder&) = delete;
    OutputFolder& operator=(const OutputFolder&) = delete;

    void write(const std::string& path, const std::string& content);
    // The run owns the frame files named by `naming` (svg, json or png, any
    // digit count) whose frames are in `frames` (its output set): commit()
    // removes those of them it did not write, so a rerun with fewer frames
    // or other formats leaves no stale frame, and jobs with their own ranges
    // sharing the folder never touch each other's.
    void own_frames(const FrameNaming& naming, const FrameSet& frames);
    // Lands the files, then removes this run's stale frames and temporaries
    // that killed runs on this machine left; returns the paths written.
    std::vector<std::string> commit();

private:
    void remove_stale_frames() const;
    std::string directory_;
    InputFiles inputs_;
    struct OwnedFrames {
        FrameNaming naming;
        FrameSet frames;
    };
    std::optional<OwnedFrames> owned_;
    bool existed_ = false, made_ = false, committed_ = false;
    OutputSet staged_;
};

// The files as one OutputFolder: all land, or none does.
std::vector<std::string> write_outputs(const std::string& directory,
                                       const std::vector<std::pair<std::string, std::string>>& files);

// Throws a Usage error when an output file is one of the inputs (the same
// file, through any path or link), before anything is written.
void refuse_overwriting_inputs(const std::vector<std::pair<std::string, std::string>>& files,
                               const std::vector<std::string>& inputs);

// The files a scene was read from: its keys' files and its intervals'
// lattice files.
std::vector<std::string> scene_inputs(const Scene& scene);

}  // namespace ib
