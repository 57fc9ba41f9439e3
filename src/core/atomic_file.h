// cohbench core — atomic output files.
//
// Every file cohbench writes goes through write_file_atomic: the content is written to a
// temporary file in the same directory, flushed, fsync'ed and renamed over the target, so a run
// killed at any moment leaves either the old file or the complete new one, never half of one.
#pragma once
#include <filesystem>
#include <string_view>

namespace cohbench {

/// Writes `content` to `path` atomically (temp file + fsync + rename). Creates parent
/// directories. Throws std::runtime_error naming the path on I/O failure.
void write_file_atomic(const std::filesystem::path& path, std::string_view content);

/// Reads a whole file; throws InvalidParameter naming the path if it is missing, a directory or
/// cannot be opened (bad input, exit 2), std::runtime_error if reading it fails part way (exit 3).
std::string read_file(const std::filesystem::path& path);

}  // namespace cohbench
