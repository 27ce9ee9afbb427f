// The planner catalogue and factory: every OMPL 1.5 geometric planner that plans a single query
// in a plain state space on the calling thread's terms. Left out: pRRT, pSBL and CForest
// (parallel by design), XXL, TSRRT, VFRRT, STRRTstar and the quotient-space planners (they need
// decompositions, task spaces, vector fields or space hierarchies), AnytimePathShortening (a
// meta-planner), Lightning/Thunder (experience databases), and SST: it steers towards random
// nearby states, headings included, and in our tests did not reach an R³ × SO(2) goal within
// 200 000 checks.
#include "manobra/planning/planners.h"

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rlrt/BiRLRT.h>
#include <ompl/geometric/planners/rlrt/RLRT.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyLBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/stride/STRIDE.h>

#include <algorithm>
#include <array>
#include <functional>

#include "manobra/planning/ompl/planner_factory.h"

namespace manobra::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

using Make = ob::PlannerPtr (*)(const ob::SpaceInformationPtr&);

template <class P>
ob::PlannerPtr make(const ob::SpaceInformationPtr& si) {
  return std::make_shared<P>(si);
}

struct Entry {
  PlannerInfo info;
  Make make;
};

// The PRM family and SPARS check for a solution on a second thread while the roadmap grows, so
// when they stop depends on thread timing: not deterministic. LBTRRT orders some of its work by
// memory addresses: its work count (and so a budget-bounded result) varies between runs.
const std::array<Entry, 34> kPlanners{{
    {{"RRTConnect", false, true, "bidirectional RRT (default)"}, &make<og::RRTConnect>},
    {{"RRT", false, true, "rapidly-exploring random tree"}, &make<og::RRT>},
    {{"RRTstar", true, true, "asymptotically optimal RRT*"}, &make<og::RRTstar>},
    {{"InformedRRTstar", true, true, "RRT* with informed sampling"}, &make<og::InformedRRTstar>},
    {{"SORRTstar", true, true, "sorted informed RRT*"}, &make<og::SORRTstar>},
    {{"RRTsharp", true, true, "RRT#"}, &make<og::RRTsharp>},
    {{"RRTXstatic", true, true, "RRTX for static worlds"}, &make<og::RRTXstatic>},
    {{"LBTRRT", true, false, "lower-bound tree RRT (near-optimal)"}, &make<og::LBTRRT>},
    {{"LazyLBTRRT", true, true, "lazy lower-bound tree RRT"}, &make<og::LazyLBTRRT>},
    {{"LazyRRT", false, true, "RRT checking edges lazily"}, &make<og::LazyRRT>},
    {{"TRRT", false, true, "transition-based RRT over state costs"}, &make<og::TRRT>},
    {{"BiTRRT", false, true, "bidirectional transition-based RRT"}, &make<og::BiTRRT>},
    {{"BITstar", true, true, "batch informed trees"}, &make<og::BITstar>},
    {{"ABITstar", true, true, "advanced batch informed trees"}, &make<og::ABITstar>},
    {{"AITstar", true, true, "adaptively informed trees"}, &make<og::AITstar>},
    {{"PRM", false, false, "probabilistic roadmap"}, &make<og::PRM>},
    {{"PRMstar", true, false, "asymptotically optimal PRM*"}, &make<og::PRMstar>},
    {{"LazyPRM", false, true, "PRM checking edges lazily"}, &make<og::LazyPRM>},
    {{"LazyPRMstar", true, true, "lazy PRM*"}, &make<og::LazyPRMstar>},
    {{"SPARS", true, false, "sparse roadmap spanner"}, &make<og::SPARS>},
    {{"SPARStwo", true, false, "sparse roadmap spanner 2"}, &make<og::SPARStwo>},
    {{"KPIECE1", false, true, "projection-guided cell exploration"}, &make<og::KPIECE1>},
    {{"BKPIECE1", false, true, "bidirectional KPIECE"}, &make<og::BKPIECE1>},
    {{"LBKPIECE1", false, true, "lazy bidirectional KPIECE"}, &make<og::LBKPIECE1>},
    {{"EST", false, true, "expansive space trees"}, &make<og::EST>},
    {{"BiEST", false, true, "bidirectional EST"}, &make<og::BiEST>},
    {{"ProjEST", false, true, "EST over a projection"}, &make<og::ProjEST>},
    {{"SBL", false, true, "single-query bidirectional lazy"}, &make<og::SBL>},
    {{"STRIDE", false, true, "EST guided by a geometric near-neighbour tree"}, &make<og::STRIDE>},
    {{"PDST", false, true, "path-directed subdivision tree"}, &make<og::PDST>},
    {{"FMT", true, true, "fast marching tree"}, &make<og::FMT>},
    {{"BFMT", true, true, "bidirectional fast marching tree"}, &make<og::BFMT>},
    {{"RLRT", false, true, "range-limited random tree"}, &make<og::RLRT>},
    {{"BiRLRT", false, true, "bidirectional range-limited random tree"}, &make<og::BiRLRT>},
}};

const std::array<PlannerInfo, kPlanners.size()> kInfos = [] {
  std::array<PlannerInfo, kPlanners.size()> out{};
  for (std::size_t i = 0; i < kPlanners.size(); ++i) out[i] = kPlanners[i].info;
  return out;
}();

const Entry* find_entry(std::string_view name) {
  const auto it = std::find_if(kPlanners.begin(), kPlanners.end(),
                               [&](const Entry& e) { return e.info.name == name; });
  return it == kPlanners.end() ? nullptr : &*it;
}

}  // namespace

std::span<const PlannerInfo> planner_catalog() {
  return kInfos;
}

std::vector<std::string> planner_names() {
  std::vector<std::string> out;
  out.reserve(kInfos.size());
  for (const PlannerInfo& p : kInfos) out.emplace_back(p.name);
  return out;
}

const PlannerInfo* find_planner(std::string_view name) {
  const Entry* e = find_entry(name);
  return e == nullptr ? nullptr : &kInfos[static_cast<std::size_t>(e - kPlanners.data())];
}

namespace detail {

ob::PlannerPtr make_planner(std::string_view name, const ob::SpaceInformationPtr& si) {
  const Entry* e = find_entry(name);
  return e == nullptr ? nullptr : e->make(si);
}

}  // namespace detail
}  // namespace manobra::planning
