// pathlab: the command line and the GUI. Every subcommand registers its
// options and what it runs in its own file (subcommands.h); main() builds the
// CLI11 app from them, parses and dispatches.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <vector>
#include "commands.h"
#include "subcommands.h"
#ifdef PATHLAB_HAVE_GUI
#include "gui_commands.h"
#endif

int main(int argc, char** argv) {
    using namespace pl::app;
    CLI::App cli{"PathLab: Veach's path integral at work (PT, LT, BPT with MIS)"};
    cli.require_subcommand(0, 1);
    std::vector<Subcommand> subcommands{addRenderCommand(cli),    addInspectCommand(cli),  addScenesCommand(cli),
                                        addReferenceCommand(cli), addConvergeCommand(cli), addStressCommand(cli)};
    subcommands.push_back(addPixelCommand(cli));
    subcommands.push_back(addTourCommand(cli));
#ifdef PATHLAB_HAVE_GUI
    subcommands.push_back(addGuiCommand(cli));
    subcommands.push_back(addScreenshotCommand(cli));
#endif
    try {
        cli.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return cli.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "pathlab: %s\n", e.what());
        return 2;
    }
    try {
        for (const Subcommand& s : subcommands)
            if (*s.command) return s.run();
#ifdef PATHLAB_HAVE_GUI
        return guiCommand(GuiOptions{});  // the window on the default scene (headless without a display)
#else
        return renderDefaultScene();
#endif
    } catch (const std::exception& e) {
        std::fprintf(stderr, "pathlab: %s\n", e.what());
        return 2;
    }
}
