// dlmflutter — command-line front end. Turns flags into Options structs, nothing else.
// Bad input (dlmf::InputError) prints every diagnostic and exits with status 2.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>

#include "commands.h"
#include "dlmf/common/error.h"
#include "dlmf/common/memory.h"

int main(int argc, char** argv) {
  dlmf::KeepFreedMemoryInProcess();  // (M, k) loops reuse their big buffers: memory.h
  CLI::App app{"dlmflutter: DLM flutter simulator with Modal Descrambling Factoring"};
  app.require_subcommand(1);
  dlmf::cli::AddMeshCommand(app);
  dlmf::cli::AddAicCommand(app);
  dlmf::cli::AddModesCommand(app);
  dlmf::cli::AddGafCommand(app);
  dlmf::cli::AddRunCommand(app);
  dlmf::cli::AddStripsCommand(app);
  dlmf::cli::AddStudyCommand(app);
  dlmf::cli::AddFactorsCommand(app);
  dlmf::cli::AddCardsCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const dlmf::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dlmflutter: error: %s\n", e.what());
    return 3;
  }
  return 0;
}
