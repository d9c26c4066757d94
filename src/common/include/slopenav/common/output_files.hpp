#pragma once
// Where a command writes its results, checked before any work starts, so that a flight is never
// flown (or a campaign run) only to find that its results cannot be written. Every error is a
// std::runtime_error naming the input that gave the path (an option such as "--out") and why.

#include <filesystem>
#include <string_view>

namespace slopenav {

/// Creates `folder` (and its parents) when missing and checks that a file can be written in it.
/// An empty path, a path through or onto a file, and a folder that takes no file are errors.
void prepareOutputFolder(const std::filesystem::path& folder, std::string_view what);

/// Checks that `file` can be written: its folder as above, and the file itself writable (an
/// existing file is left as it is). An empty path and a folder of that name are errors.
void checkOutputFile(const std::filesystem::path& file, std::string_view what);

/// Writes `text` as the whole of `file`; throws naming the file when any of it is not written.
void writeTextFile(const std::filesystem::path& file, std::string_view text);

}  // namespace slopenav
