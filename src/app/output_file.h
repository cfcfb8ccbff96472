#pragma once
// Where a command's output goes, checked before anything is written. Every output of rigscope
// (weights JSON, render PNG, export, the editor's screenshot and layout) goes through here:
//  - it never lands on one of the files the job read (the model and every file Assimp opened for
//    it: a glTF's buffers, an .md5anim beside its .md5mesh), compared by device and inode after
//    following links, so a symlink, a hard link or "dir/../M" is caught too;
//  - "-" is standard output; an existing character device, FIFO or socket is written through
//    (so /dev/null, /dev/stdout and a pipe into another program work and the node survives);
//  - a regular file (or a new name) is replaced atomically (app/atomic_file.h), all parts or none;
//  - a folder, a block device or a pipe with no reader is refused.

#include <string>
#include <vector>

#include "app/atomic_file.h"

namespace app {

// Returns "refusing to write over the input 'M'" when `output` names the same file as one of
// `inputs` (device and inode, links followed), else an empty string. Missing files match nothing.
std::string refuse_input_overwrite(const std::string& output, const std::vector<std::string>& inputs);

// Writes `parts` (the first is the main file; a multi-file format's siblings follow) as the
// header describes. Several parts must all be regular files or new names. Returns an empty
// string, or the reason (one sentence naming the path); on failure an existing regular file is
// left as it was and no temporary file remains.
std::string write_output(const std::vector<FilePart>& parts, const std::vector<std::string>& inputs);

// write_output for one file.
std::string write_output(const std::string& path, const std::string& bytes, const std::vector<std::string>& inputs);

}  // namespace app
