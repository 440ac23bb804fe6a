// Helpers shared by the headless subcommands.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace cli {

/// Prints "rlpr-lab: <message>" to stderr and ends the command with exit code `code`.
[[noreturn]] void fail(const std::string& message, int code = 1);

/// Parses "X,Y,THETA" (metres, metres, degrees) into three numbers; fails naming the flag.
void parsePose(const std::string& text, const std::string& flag, double& x, double& y,
               double& thetaDeg);

/// The default map shipped in maps/ (absolute path into the source tree, or relative fallback).
std::string defaultMapPath();

}  // namespace cli
