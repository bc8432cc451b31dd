// How the `feature_curves` tool writes its files.  Every output goes to a
// temporary file in the folder of its destination, created before the
// detection runs (so that a bad path fails early) and renamed onto the
// destination only once every output is complete: a run that fails or is
// interrupted leaves the destinations as they were, and no partial file.
#ifndef FEATURE_CURVES_TOOL_ATOMIC_OUTPUT_H
#define FEATURE_CURVES_TOOL_ATOMIC_OUTPUT_H

#include "Types.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace feature_curves_tool {

/// A file written under a temporary name in the folder of `path`, then renamed
/// onto `path` by `commit()`; destroyed uncommitted, it removes the temporary
/// file and leaves `path` untouched.  The rename is atomic on POSIX file
/// systems: a reader sees the old file or the whole new one.
class Atomic_output
{
public:
  /// Creates the temporary file.
  /// \throws Output_error if `path` is a folder or its folder is not writable.
  explicit Atomic_output(const std::string& path) : m_path(path)
  {
    namespace fs = std::filesystem;
    std::error_code error;
    if (fs::is_directory(path, error)) throw Output_error("cannot write '" + path + "': it is a folder");
    const fs::path target(path);
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string pattern = (folder / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0)
      throw Output_error("cannot write '" + path + "': " + std::strerror(errno));
    m_temporary = name.data();
    // mkstemp creates the file for its owner only; give it the mode that the
    // destination has, or that a new file would get.
    struct stat existing;
    ::fchmod(fd, ::stat(path.c_str(), &existing) == 0 ? (existing.st_mode & 07777) : new_file_mode());
    ::close(fd);
  }

  Atomic_output(const Atomic_output&) = delete;
  Atomic_output& operator=(const Atomic_output&) = delete;

  ~Atomic_output()
  {
    if (m_committed) return;
    m_stream.reset();
    std::remove(m_temporary.c_str());
  }

  const std::string& path() const { return m_path; }
  const std::string& temporary_path() const { return m_temporary; }

  /// The stream on the temporary file (opened on the first call).
  std::ostream& stream()
  {
    if (!m_stream) {
      m_stream = std::make_unique<std::ofstream>(m_temporary, std::ios::binary | std::ios::trunc);
      if (!*m_stream) throw Output_error("cannot write '" + m_path + "'");
    }
    return *m_stream;
  }

  /// Closes the stream, if opened.  \throws Output_error if writing failed.
  void close()
  {
    if (!m_stream) return;
    m_stream->close();
    const bool failed = m_stream->fail();
    m_stream.reset();
    if (failed) throw Output_error("error while writing '" + m_path + "' (disk full?)");
  }

  /// Closes the file and renames it onto the destination.
  /// \throws Output_error if writing or renaming failed.
  void commit()
  {
    close();
    if (std::rename(m_temporary.c_str(), m_path.c_str()) != 0)
      throw Output_error("cannot write '" + m_path + "': " + std::strerror(errno));
    m_committed = true;
  }

private:
  static mode_t new_file_mode()
  {
    const mode_t mask = ::umask(0); // reading the mask sets it: put it back
    ::umask(mask);
    return 0666 & ~mask;
  }

  std::string m_path, m_temporary;
  std::unique_ptr<std::ofstream> m_stream;
  bool m_committed = false;
};

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_ATOMIC_OUTPUT_H
