// Plugins: the example plugin is loaded, used, and stays loaded exactly as long as needed.
#include "manobra/mission/plugin.h"

#include <dlfcn.h>

#include <filesystem>

#include "command.h"
#include "engine_util.h"
#include "temp_dir.h"

namespace manobra::mission::test {
namespace {

bool is_loaded(const char* path) {
  void* h = dlopen(path, RTLD_NOW | RTLD_NOLOAD);
  if (!h) return false;
  dlclose(h);
  return true;
}

constexpr const char* kMission = R"(
  <MMAN="a"> <MAC="countdown" FROM="2"></MAC> <TTRANS="done" JPM="b"> </MMAN>
  <MMAN="b"> <TTRANS="odd_second" EXEC="1" JPM="END" TIME="0.5"> </MMAN>)";

TEST(Plugin, ExamplePluginAddsAnActionAndATransition) {
  Registry reg = test_registry();
  const auto loaded = load_plugin(EXAMPLE_PLUGIN, reg);
  ASSERT_EQ(loaded.status, PluginStatus::Ok) << loaded.message;
  EXPECT_EQ(loaded.actions, 1u);
  EXPECT_EQ(loaded.transitions, 1u);
  ASSERT_TRUE(reg.find_action("contagem"));  // by its alias
  EXPECT_EQ(reg.find_action("countdown")->params.at(0).name, "FROM");
  const auto r = run_text(kMission, {.step = 100'000}, &reg);
  EXPECT_EQ(times(r.events, "countdown"), (std::vector<Micros>{0.1_s, 0.2_s, 0.3_s}));
  EXPECT_EQ(times(r.events, "tick"), std::vector<Micros>{1.3_s});
  EXPECT_EQ(r.result.outcome, RunOutcome::Completed);
  EXPECT_EQ(r.result.mission_time, 1.3_s);
  EXPECT_NE(r.jsonl.find("\"event\":\"countdown\",\"sequence\":\"main\",\"maneuver\":\"a\","
                         "\"action\":\"countdown\",\"left\":2}"),
            std::string::npos)
      << r.jsonl;
}

// dlopen looks a name without a slash up on the library path; --plugin names a file.
TEST(Plugin, ANameWithoutASlashIsTheFileInTheWorkingDirectory) {
  const manobra::test::TempDir dir("plugin");
  std::filesystem::copy_file(EXAMPLE_PLUGIN, dir / "libx.so");
  dir.write("libc.so.6", "not a library\n");
  const std::string manobra = "'" MANOBRA_EXE "'";
  auto r = manobra::test::run_command(manobra + " list-actions --plugin libx.so", dir.path(),
                                      dir.path());
  EXPECT_EQ(r.exit, 0) << r.err;
  EXPECT_NE(r.out.find("countdown"), std::string::npos) << r.out;
  // The file here, not the system's C library (which has no MANOBRA_PLUGIN entry point).
  r = manobra::test::run_command(manobra + " list-actions --plugin libc.so.6", dir.path(),
                                 dir.path());
  EXPECT_EQ(r.exit, 1);
  EXPECT_NE(r.err.find("manobra: plugin libc.so.6: cannot open: "), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("entry point"), std::string::npos) << r.err;
}

TEST(Plugin, TheLibraryOutlivesEverythingCreatedFromIt) {
  ASSERT_FALSE(is_loaded(EXAMPLE_PLUGIN));
  {
    std::optional<MissionModel> model;
    {
      Registry reg = test_registry();
      ASSERT_EQ(load_plugin(EXAMPLE_PLUGIN, reg).status, PluginStatus::Ok);  // handle dropped
      model = load(kMission, reg);
      ASSERT_TRUE(model);
    }  // the registry is gone; the model's copies still hold the library
    EXPECT_TRUE(is_loaded(EXAMPLE_PLUGIN));
    MissionRun run(*model, {.step = 100'000});
    EXPECT_EQ(run.run().outcome, RunOutcome::Completed);
  }
  EXPECT_FALSE(is_loaded(EXAMPLE_PLUGIN));  // nothing left: unloaded
}

TEST(Plugin, ErrorsNameTheLibraryAndAddNothing) {
  struct Case {
    const char* path;
    PluginStatus status;
    const char* says;
  };
  const Case cases[] = {
      {"/nonexistent/libnothing.so", PluginStatus::CannotOpen, "cannot open"},
      {BAD_PLUGIN_1, PluginStatus::NoEntryPoint, "no MANOBRA_PLUGIN entry point"},
      {BAD_PLUGIN_2, PluginStatus::AbiMismatch, "built for plugin ABI 9999"},
      {BAD_PLUGIN_3, PluginStatus::RegistrationFailed, "action \"wait\" is already registered"},
      {BAD_PLUGIN_4, PluginStatus::RegistrationFailed, "registration threw: no licence"},
  };
  for (const auto& c : cases) {
    Registry reg = test_registry();
    const auto before = reg.actions().size();
    const auto r = load_plugin(c.path, reg);
    EXPECT_EQ(r.status, c.status) << c.path;
    EXPECT_NE(r.message.find(c.path), std::string::npos) << r.message;
    EXPECT_NE(r.message.find(c.says), std::string::npos) << r.message;
    EXPECT_EQ(r.library, nullptr);
    EXPECT_EQ(reg.actions().size(), before) << "all or nothing";
    EXPECT_FALSE(reg.find_action("fresh_action"));
  }
}

}  // namespace
}  // namespace manobra::mission::test
