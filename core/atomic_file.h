#pragma once
// Atomic output files: every CSV/JSON/mesh the project writes goes to a temporary file in the
// destination's folder and is renamed over the destination only when complete, so a reader (or a
// resumed run) never sees a half-written file.

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace unipoint {

// Writes `contents` to `path` atomically; creates parent folders. Throws std::runtime_error
// naming the path on any failure, leaving the previous file (if any) untouched.
void write_file_atomic(const std::filesystem::path& path, std::string_view contents);

// Streaming form: write through stream(), then commit(). Destroying an uncommitted writer removes
// its temporary file and leaves the destination as it was.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::filesystem::path path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  std::ofstream& stream() { return out_; }
  // Flushes, syncs and renames onto the destination. Throws on failure.
  void commit();
  const std::filesystem::path& temp_path() const { return temp_path_; }

 private:
  std::filesystem::path path_;
  std::filesystem::path temp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

// Reads a whole file; throws naming the path if it cannot be read.
std::string read_file(const std::filesystem::path& path);

}  // namespace unipoint
