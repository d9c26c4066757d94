#pragma once
// For tests of error paths: the message a call fails with.

#include <string>

namespace slopenav::test {

/// The message of the `Exception` that `fn` throws; "" when it throws none.
template <typename Exception, typename Fn>
std::string messageOf(Fn&& fn) {
  try {
    fn();
  } catch (const Exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace slopenav::test
