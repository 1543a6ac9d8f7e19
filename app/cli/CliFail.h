#pragma once
// Every fivrs-cli failure is one "error: ..." line on stderr and exit code 2 (INTERFACES.md).
#include <iostream>
#include <string>

namespace fivrs::cli {

inline int fail(const std::string& message) {
  std::cerr << "error: " << message << "\n";
  return 2;
}

}  // namespace fivrs::cli
