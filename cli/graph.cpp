// `manobra graph FILE [--format dot|svg|mermaid] [-o OUT] [--root DIR] [--plugin LIB…]`
// The mission's directed graph; SVG is rendered by Graphviz's `dot -Tsvg`.
#include "manobra/mission/graph.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>

#include "commands.h"
#include "manobra/mission/loader.h"
#include "manobra/support/files.h"
#include "manobra/support/process.h"
#include "output.h"
#include "plugins.h"

extern char** environ;

namespace manobra::cli {
namespace {

using namespace manobra::mission;

struct GraphArgs {
  std::string file;
  std::string format = "dot";
  std::string out;
  std::string root;
  std::vector<std::string> plugins;
};

/// Pipes `dot_text` through `dot -Tsvg`, writing to `out` (stdout when empty).
int render_svg(const std::string& dot_text, const std::string& out) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) {
    std::cerr << "manobra: cannot create a pipe: " << std::strerror(errno) << '\n';
    return 1;
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[1]);
  std::vector<std::string> argv_s = {"dot", "-Tsvg"};
  if (!out.empty()) argv_s.insert(argv_s.end(), {"-o", out});
  std::vector<char*> argv;
  for (auto& s : argv_s) argv.push_back(s.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, "dot", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[0]);
  if (spawned != 0) {
    ::close(pipe_fds[1]);
    std::cerr << "manobra: cannot run Graphviz's dot (" << std::strerror(spawned)
              << "): install graphviz\n";
    return 1;
  }
  std::cout.flush();
  const char* p = dot_text.data();
  std::size_t left = dot_text.size();
  while (left > 0) {
    const ssize_t n = ::write(pipe_fds[1], p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ::close(pipe_fds[1]);
  const int status = support::reap(pid);
  if (left > 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::cerr << "manobra: Graphviz's dot failed";
    if (WIFEXITED(status)) std::cerr << " (exit " << WEXITSTATUS(status) << ")";
    std::cerr << '\n';
    return 1;
  }
  return 0;
}

int run_graph(const GraphArgs& a) {
  if (!a.out.empty()) {
    std::vector<NamedPath> inputs, outputs;
    inputs.push_back({"the mission", a.file});
    outputs.push_back({"-o", a.out});
    if (!outputs_apart(inputs, outputs)) return 2;
  }
  Registry registry;
  if (!make_registry(a.plugins, registry, std::cerr)) return 1;
  const std::optional<std::filesystem::path> root =
      a.root.empty() ? std::nullopt : std::optional<std::filesystem::path>(a.root);
  const LoadResult r = load_mission_file(a.file, registry, root);
  if (r.status != LoadStatus::Ok) {
    for (const auto& d : r.diagnostics) std::cerr << format_diagnostic(d) << '\n';
    return 1;
  }
  const std::string text =
      mission_graph(*r.mission, a.format == "mermaid" ? GraphFormat::Mermaid : GraphFormat::Dot);
  if (a.format == "svg") {
    if (a.out.empty()) return render_svg(text, a.out);
    // Graphviz writes into a temporary beside the file, renamed into place once it succeeded.
    auto out = support::AtomicFile::create(a.out);
    if (!out) {
      std::cerr << "manobra: " << support::format_file_error(out.error()) << '\n';
      return 1;
    }
    if (const int rc = render_svg(text, out->temporary().string()); rc != 0) return rc;
    if (auto committed = out->commit(); !committed) {
      std::cerr << "manobra: " << support::format_file_error(committed.error()) << '\n';
      return 1;
    }
    return 0;
  }
  if (a.out.empty()) {
    std::cout << text;
    return std::cout ? 0 : 1;
  }
  return write_output(a.out, text) ? 0 : 1;
}

}  // namespace

Runner setup_graph(CLI::App& sub) {
  auto args = std::make_shared<GraphArgs>();
  sub.add_option("file", args->file, "mission file")->required()->type_name("FILE");
  sub.add_option("--format", args->format, "dot (default), svg (through Graphviz) or mermaid")
      ->check(CLI::IsMember({"dot", "svg", "mermaid"}));
  sub.add_option("-o,--out", args->out, "write here instead of stdout")->type_name("OUT");
  sub.add_option("--root", args->root, "mission root that LFILE paths stay inside")
      ->type_name("DIR")
      ->check(CLI::ExistingDirectory);
  add_plugin_option(&sub, args->plugins);
  return [args] { return run_graph(*args); };
}

}  // namespace manobra::cli
