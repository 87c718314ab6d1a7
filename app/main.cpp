// Copyright (c) 2026 the skelhex authors
// SPDX-License-Identifier: GPL-3.0-or-later
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <new>
#include <string>

#include "cli_options.h"
#include "commands.h"
#include "log.h"
#include "skelhex/core/error.h"

namespace {

/// CLI11's message on one line, with where to find the usage.
std::string usage_error_text(std::string message)
{
    for (char& c : message) {
        if (c == '\n') c = ' ';
    }
    while (!message.empty() && message.back() == ' ') message.pop_back();
    return message + " (skelhex --help for the usage)";
}

}  // namespace

int main(int argc, char** argv)
{
    using namespace skelhex::cli;
    CLI::App app;
    CommandLine line;
    declare_options(app, line);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        log_error(usage_error_text(e.what()));
        return exit_usage;
    }
    set_verbosity(line.quiet ? Verbosity::quiet
                             : (line.verbose ? Verbosity::verbose : Verbosity::normal));
    try {
        if (line.mesh_app->parsed()) return run_mesh(line.mesh);
        if (line.skeleton_app->parsed()) return run_skeleton(line.skeleton);
        if (line.quality_app->parsed()) return run_quality(line.quality);
        if (line.check_app->parsed()) return run_check(line.check);
    } catch (const skelhex::InputError& e) {
        log_error(e.what());
        return exit_input;
    } catch (const skelhex::IoError& e) {
        log_error(e.what());
        return exit_input;
    } catch (const skelhex::SolverError& e) {
        log_error(e.what());
        return exit_solver;
    } catch (const skelhex::InternalError& e) {
        log_error(std::string(e.what()) + " (a defect of skelhex: please report it with the input)");
        return exit_solver;
    } catch (const std::bad_alloc&) {
        log_error("out of memory");
        return exit_solver;
    } catch (const std::exception& e) {
        log_error(std::string("unexpected failure: ") + e.what());
        return exit_solver;
    }
    return exit_usage;
}
