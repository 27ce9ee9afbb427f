// A bench planner plugin whose planners fail for real, each in its own way, inside the child
// that runs them: a write to the first page (SIGSEGV), an uncaught logic_error (std::terminate,
// SIGABRT), an endless loop that ignores OMPL's termination condition (the wall limit), and
// allocation until the memory limit refuses (std::bad_alloc).
#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

#include <chrono>
#include <csignal>
#include <cstring>
#include <list>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

namespace ob = ompl::base;

enum class Trouble { Segfault, Throw, Hang, Hog };

// An address in the never-mapped first page, read at run time: the write below really happens
// and really faults (not null, so that UBSan's null check does not end the child first).
int* volatile g_target = reinterpret_cast<int*>(64);  // NOLINT(performance-no-int-to-ptr)

class TroublePlanner final : public ob::Planner {
 public:
  TroublePlanner(const ob::SpaceInformationPtr& si, const char* name, Trouble t)
      : ob::Planner(si, name), trouble_(t) {}
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition&) override {
    switch (trouble_) {
      case Trouble::Segfault:
        // Die of the signal as an uninstrumented plugin would: under AddressSanitizer its own
        // handler would otherwise report the fault and exit 1.
        std::signal(SIGSEGV, SIG_DFL);
        *g_target = 42;
        break;
      case Trouble::Throw:
        throw std::logic_error("TroubleThrow: a planner bug");
      case Trouble::Hang:
        for (;;) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      case Trouble::Hog: {
        std::list<std::vector<char>> blocks;
        for (;;) {
          blocks.emplace_back(16u << 20);
          std::memset(blocks.back().data(), 1, blocks.back().size());
        }
      }
    }
    return ob::PlannerStatus::CRASH;
  }

 private:
  Trouble trouble_;
};

}  // namespace

extern "C" void manobra_bench_planner(const char* name, const ob::SpaceInformationPtr& si,
                                      ob::PlannerPtr& out) {
  const struct {
    const char* name;
    Trouble trouble;
  } kinds[] = {{"TroubleSegfault", Trouble::Segfault},
               {"TroubleThrow", Trouble::Throw},
               {"TroubleHang", Trouble::Hang},
               {"TroubleHog", Trouble::Hog}};
  for (const auto& k : kinds)
    if (std::strcmp(name, k.name) == 0)
      out = std::make_shared<TroublePlanner>(si, k.name, k.trouble);
}
