// ascendo's executable entry point; the program itself is ascendo::cli::run (main.cpp).
#include "commands.hpp"

int main(int argc, char** argv) { return ascendo::cli::run(argc, argv); }
