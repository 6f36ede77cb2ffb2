// The render options that several subcommands share (--scene, --algo, --mis,
// --max-length, --size, ...): bound to a CLI11 subcommand, then turned into
// RenderOptions once the command line has been parsed.
#pragma once
#include <CLI/CLI.hpp>
#include <string>
#include "commands.h"

namespace pl::app {

struct RenderFlags {
    RenderOptions options;                                                   // the options CLI11 can fill in directly
    std::string algo = "bpt", mis = "power", sampler = "independent", size;  // text until resolveRenderFlags
};

// --scene --camera --algo --mis --max-length --size --seed --techniques --rr --explicit-mis --sampler
void addRenderFlags(CLI::App& command, RenderFlags& flags);

// --no-default-light: for the commands that load a scene once (render, inspect,
// reference, converge); the GUI always lights a scene without light by default.
void addNoDefaultLightFlag(CLI::App& command, RenderOptions& options);

// The options with algorithm, heuristic and size read from their text, the
// technique list checked. Throws std::invalid_argument.
RenderOptions resolveRenderFlags(const RenderFlags& flags);

}  // namespace pl::app
