// Files that appear whole or not at all. Every output of the project (bed files, checkpoints,
// metrics.json, CSV tables, VTK frames, the generated pages) is written under `path`.partial and
// renamed over `path` only once it is complete and on disk: a reader - or a later run deciding
// whether a result exists - sees the old file or the whole new one, never part of one. A writer
// that throws leaves no partial file and the old file untouched, and its exception propagates.
#pragma once

#include <functional>
#include <iosfwd>
#include <string>

namespace tillage::dem {

// `bytes` as the new content of `path`. Throws ConfigError naming the file if it cannot be written.
void write_file_atomically(const std::string& path, const std::string& bytes);
// What `write` puts on the stream as the new content of `path` (a stream in a failed state after
// `write` counts as a failed write).
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);
// For writers that open the file themselves (VTK's): `write(partial)` must create the file named
// `partial` or throw.
void write_file_atomically_by_name(const std::string& path,
                                   const std::function<void(const std::string& partial)>& write);

}  // namespace tillage::dem
