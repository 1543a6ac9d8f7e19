#pragma once
// Runs a fivrs-cli command in-process with std::cout and std::cerr captured: its exit code and
// both texts (an exception the command lets escape lands in err, as main() would print it).
#include <exception>
#include <iostream>
#include <sstream>
#include <string>

namespace fivrs::test {

struct CliRun {
  int rc = -1;
  std::string out, err;
};

template <typename F> CliRun captureCli(F&& command) {
  std::ostringstream out, err;
  std::streambuf* o = std::cout.rdbuf(out.rdbuf());
  std::streambuf* e = std::cerr.rdbuf(err.rdbuf());
  CliRun r;
  try {
    r.rc = command();
  } catch (const std::exception& ex) {
    r.err = ex.what();
  }
  std::cout.rdbuf(o);
  std::cerr.rdbuf(e);
  r.out = out.str();
  r.err += err.str();
  return r;
}

}  // namespace fivrs::test
