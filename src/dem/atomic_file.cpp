#include "dem/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "dem/types.h"

namespace tillage::dem {

namespace {

std::string partial_name(const std::string& path) { return path + ".partial"; }

// Flushed to disk before the rename, so that a crash cannot leave the new name on missing data.
void sync_and_rename(const std::string& partial, const std::string& path) {
  const int fd = ::open(partial.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw ConfigError("cannot write " + path + ": " + partial + " was not created: " + std::strerror(errno));
  const bool synced = ::fsync(fd) == 0;
  const std::string why = std::strerror(errno);
  ::close(fd);
  if (!synced) throw ConfigError("write failed: " + partial + ": " + why);
  if (std::rename(partial.c_str(), path.c_str()) != 0)
    throw ConfigError("cannot rename " + partial + " to " + path + ": " + std::strerror(errno));
}

}  // namespace

void write_file_atomically_by_name(const std::string& path,
                                   const std::function<void(const std::string& partial)>& write) {
  const std::string partial = partial_name(path);
  try {
    write(partial);
    sync_and_rename(partial, path);
  } catch (...) {
    std::remove(partial.c_str());
    throw;
  }
}

void write_file_atomically(const std::string& path, const std::string& bytes) {
  write_file_atomically_by_name(path, [&bytes](const std::string& partial) {
    const int fd = ::open(partial.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) throw ConfigError("cannot write " + partial + ": " + std::strerror(errno));
    size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t w = ::write(fd, bytes.data() + done, bytes.size() - done);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) {
        const std::string why = std::strerror(errno);
        ::close(fd);
        throw ConfigError("write failed: " + partial + ": " + why);
      }
      done += static_cast<size_t>(w);
    }
    if (::close(fd) != 0) throw ConfigError("write failed: " + partial + ": " + std::strerror(errno));
  });
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  std::ostringstream out;
  write(out);
  if (!out) throw ConfigError("write failed: " + path + ": the writer's stream failed");
  write_file_atomically(path, out.str());
}

}  // namespace tillage::dem
