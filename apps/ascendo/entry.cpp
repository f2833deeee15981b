// ascendo's executable entry point; the program itself is ascendo::cli::run (main.cpp).
#include <csignal>

#include "commands.hpp"

int main(int argc, char** argv) {
  // Past a file-size limit (ulimit -f) a write fails with EFBIG, which the writers
  // report and clean up after, instead of the process being killed mid-output.
  std::signal(SIGXFSZ, SIG_IGN);
  return ascendo::cli::run(argc, argv);
}
