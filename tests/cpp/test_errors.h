// Checks on thrown errors shared by the C++ tests.
#pragma once
#include <gtest/gtest.h>

#include <exception>
#include <string>
#include <vector>

namespace hitmm::test {

// Runs `call` and checks it throws exactly E with every one of `parts` in its message.
template <class E, class F>
void expect_error(F&& call, const std::vector<std::string>& parts) {
  try {
    call();
    ADD_FAILURE() << "no exception; expected one mentioning '" << parts.front() << "'";
  } catch (const E& e) {
    const std::string message = e.what();
    for (const std::string& part : parts) {
      EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

// The message of the E that f throws; a test failure (and "") when it throws none.
template <typename E, typename F>
std::string message_of(F&& f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  ADD_FAILURE() << "no exception of the expected type was thrown";
  return "";
}

}  // namespace hitmm::test
