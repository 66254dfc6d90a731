// Entry point: a subcommand runs the headless CLI.
#include "cli/cli.h"

int main(int argc, char** argv) { return platefit::runCli(argc, argv); }
