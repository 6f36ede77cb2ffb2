// The subcommands of `pathlab`. Each is registered on the CLI11 app by one
// function in its own file (render_command.cpp: addRenderCommand, ...): it
// binds the subcommand's options and returns what to run when the command
// line names it. main() only registers them, parses and dispatches.
#pragma once
#include <CLI/CLI.hpp>
#include <functional>

namespace pl::app {

struct Subcommand {
    CLI::App* command = nullptr;  // *command is true when the command line names it
    // Runs it once the command line is parsed: the exit code. A bad value
    // throws a std::exception whose message is the one line to print (exit code 2).
    std::function<int()> run;
};

Subcommand addRenderCommand(CLI::App& cli);     // render_command.cpp
Subcommand addInspectCommand(CLI::App& cli);    // inspect_command.cpp
Subcommand addScenesCommand(CLI::App& cli);     // scenes_command.cpp
Subcommand addReferenceCommand(CLI::App& cli);  // reference_command.cpp
Subcommand addConvergeCommand(CLI::App& cli);   // converge_command.cpp
Subcommand addStressCommand(CLI::App& cli);     // stress_command.cpp
Subcommand addPixelCommand(CLI::App& cli);      // pixel_command.cpp
Subcommand addTourCommand(CLI::App& cli);       // tour_command.cpp
// Built with the GUI only:
Subcommand addGuiCommand(CLI::App& cli);         // gui_command.cpp
Subcommand addScreenshotCommand(CLI::App& cli);  // screenshot_command.cpp

}  // namespace pl::app
