#include "cli.hpp"

int main(int argc, char** argv) { return softgrasp::cli::run(argc, argv); }
