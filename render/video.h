#pragma once
// A video from a frame sequence, through the ffmpeg program where it is installed.
#include <string>

namespace anticipate::render {

// True if an executable named `program` is in a folder of PATH.
bool ProgramOnPath(const std::string& program);
inline bool FfmpegAvailable() { return ProgramOnPath("ffmpeg"); }

// Encodes frames_dir/000000.png ... at `fps` into `output` (H.264, yuv420p).
// Returns false, with the reason in `message`, when ffmpeg is missing or fails.
bool EncodeVideo(const std::string& frames_dir, double fps, const std::string& output, std::string& message);

}  // namespace anticipate::render
