// Atomic, checked output: the bytes go to a temporary file in the target's directory, are flushed and
// fsync'ed, and replace the target by rename(2). A failed write leaves no file behind and an existing target
// untouched. Throws std::runtime_error with a one-line reason.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace sgv::exporters {

void write_file_atomically(const std::string& path, std::span<const std::uint8_t> bytes);
void write_file_atomically(const std::string& path, const std::string& text);

// Writes several files so that either all appear or none does (e.g. a .gltf and its .bin): every file is
// written to a temporary first; only when all succeeded are they renamed into place.
// A file's bytes are the concatenation of `pieces` (borrowed: they must outlive the call), so that big
// buffers are written where they lie, without being copied into one.
struct OutputFile {
  std::string path;
  std::vector<std::span<const std::uint8_t>> pieces;
};
void write_files_atomically(const std::vector<OutputFile>& files);

// Whether each file is fsync'ed before its rename (the default). Without, a crash of the process still leaves
// the old file or the whole new one (rename(2) is atomic), but a power loss may not: `sgv batch` turns it off
// in its workers and syncs the output directory's file system once at the end (syncfs(2)).
void set_fsync_each_file(bool on);

// Lower-case extension with the dot, e.g. ".glb"; empty if none.
std::string extension_of(const std::string& path);

}  // namespace sgv::exporters
