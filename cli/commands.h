// Each subcommand adds itself to the application; main() only dispatches.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace manobra::cli {

/// A subcommand's run function returns the process exit code.
using Runner = std::function<int()>;

/// Adds the subcommand's options to `app` and returns what runs when it is chosen.
/// Exit codes: 0 success, 1 the input has errors (or the run failed), 2 usage errors.

/// `run`: exit 0 completed, 1 load errors or failed, 2 usage, 3 aborted, 4 timeout.
Runner setup_run(CLI::App& sub);

/// `map info FILE [--json]`, `map generate KIND --out FILE [--seed N] [--resolution R] [--size
/// X,Y,Z]`.
Runner setup_map(CLI::App& sub);

/// `check FILE… [--log PATH] [--root DIR] [--json]`: exit 0 no errors, 1 errors, 2 usage.
Runner setup_check(CLI::App& sub);

/// `graph FILE [--format dot|svg|mermaid] [-o OUT] [--root DIR]`.
Runner setup_graph(CLI::App& sub);

/// `list-actions [--json]`, `list-transitions [--json]`.
Runner setup_list_actions(CLI::App& sub);
Runner setup_list_transitions(CLI::App& sub);

/// `batch SPEC […]`, `batch merge RESULTS…`: exit 0 all passed, 1 some did not, 2 usage or
/// spec errors, 3 interrupted.
Runner setup_batch(CLI::App& sub);

/// `bench SPEC [--log PATH] [--db PATH] [--report DIR]`: exit 0 ran (crashed runs are data),
/// 1 an output could not be written, 2 usage or spec errors, 3 interrupted.
Runner setup_bench(CLI::App& sub);

/// `serve [--listen HOST:PORT] [--root DIR] [--maps DIR] [--store FILE] [--token-file FILE]
/// [--max-runs N] [--plugin LIB]…`: exit 0 stopped by SIGINT/SIGTERM, 1 cannot start, 2 usage.
Runner setup_serve(CLI::App& sub);

}  // namespace manobra::cli
