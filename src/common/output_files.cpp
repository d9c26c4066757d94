#include "slopenav/common/output_files.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace slopenav {

namespace {

[[noreturn]] void fail(std::string_view what, const std::filesystem::path& path, std::string_view why) {
  throw std::runtime_error(fmt::format("{}: cannot write to '{}': {}", what, path.string(), why));
}

// Opens `file` for appending (which creates it but never truncates it); whether that worked.
bool opensForWriting(const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::app);
  return out.good();
}

}  // namespace

void prepareOutputFolder(const std::filesystem::path& folder, std::string_view what) {
  if (folder.empty()) fail(what, folder, "the path is empty (give a folder)");
  std::error_code error;
  if (std::filesystem::exists(folder, error) && !std::filesystem::is_directory(folder, error))
    fail(what, folder, "it is a file, not a folder");
  std::filesystem::create_directories(folder, error);
  if (error) fail(what, folder, error.message());
  // Permissions alone do not tell (an administrator writes anywhere, a read-only mount refuses
  // everyone): try it.
  const std::filesystem::path probe = folder / ".slopenav-write-check";
  const bool writable = opensForWriting(probe);
  std::filesystem::remove(probe, error);
  if (!writable) fail(what, folder, "a file cannot be created in this folder");
}

void checkOutputFile(const std::filesystem::path& file, std::string_view what) {
  if (file.empty()) fail(what, file, "the path is empty (give a file)");
  if (file.has_parent_path()) prepareOutputFolder(file.parent_path(), what);
  if (std::filesystem::is_directory(file)) fail(what, file, "it is a folder, not a file");
  const bool existed = std::filesystem::exists(file);
  const bool writable = opensForWriting(file);
  std::error_code error;
  if (!existed) std::filesystem::remove(file, error);
  if (!writable) fail(what, file, "the file cannot be opened for writing");
}

void writeTextFile(const std::filesystem::path& file, std::string_view text) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
  out.close();
  if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", file.string()));
}

}  // namespace slopenav
