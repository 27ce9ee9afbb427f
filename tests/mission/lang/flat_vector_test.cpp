// FlatVector: the model's arrays, on their own 2 MiB-aligned blocks once they are large, copied
// and grown like any vector; a large model's copy outlives the original.
#include "manobra/mission/flat_vector.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <string>

#include "lang_test_util.h"

namespace manobra::mission::test {
namespace {

constexpr std::uintptr_t kTwoMiB = std::uintptr_t{2} << 20;

bool two_mib_aligned(const void* p) {
  return reinterpret_cast<std::uintptr_t>(p) % kTwoMiB == 0;
}

TEST(FlatVector, LargeBuffersStartOnAHugePageBoundary) {
  FlatVector<std::uint32_t> v;
  v.reserve(flat_memory::kLargeBlock / sizeof(std::uint32_t) + 1);
  EXPECT_TRUE(two_mib_aligned(v.data()));
  FlatVector<std::uint32_t> small(16, 7u);
  EXPECT_EQ(small[15], 7u);
}

TEST(FlatVector, GrowsAcrossTheLargeBlockSizeKeepingItsContent) {
  FlatVector<std::uint64_t> v;
  const std::size_t n = 3 * flat_memory::kLargeBlock / sizeof(std::uint64_t);
  for (std::size_t i = 0; i < n; ++i) v.push_back(i * 2654435761u);
  ASSERT_EQ(v.size(), n);
  for (std::size_t i = 0; i < n; i += 4099) ASSERT_EQ(v[i], i * 2654435761u) << i;
  EXPECT_EQ(v.back(), (n - 1) * 2654435761u);
  v.clear();
  v.shrink_to_fit();  // back below the large size: released by the same path it came from
  EXPECT_EQ(v.capacity(), 0u);
}

TEST(FlatVector, ACopyOfALargeVectorOutlivesTheOriginal) {
  std::optional<FlatVector<std::uint32_t>> original(std::in_place, flat_memory::kLargeBlock / 2,
                                                    0u);
  for (std::size_t i = 0; i < original->size(); ++i) (*original)[i] = static_cast<std::uint32_t>(i);
  const FlatVector<std::uint32_t> copy = *original;
  original.reset();
  ASSERT_EQ(copy.size(), flat_memory::kLargeBlock / 2);
  for (std::size_t i = 0; i < copy.size(); i += 1021) ASSERT_EQ(copy[i], i);
}

// 60 000 maneuvers: the maneuver, action and transition arrays pass the large block size.
std::string many_maneuvers(int n) {
  std::string s;
  for (int i = 0; i < n; ++i) {
    const std::string name = "leg_" + std::to_string(i);
    const std::string next = i + 1 < n ? "leg_" + std::to_string(i + 1) : std::string("END");
    s.append("<MMAN=\"").append(name).append("\"><MAC=\"wait\" DURATION=\"");
    s.append(std::to_string(i)).append(".25\"></MAC><TTRANS=\"done\" JPM=\"");
    s.append(next).append("\" TIME=\"0.5\"></MMAN>\n");
  }
  return s;
}

TEST(FlatVector, ACopyOfALargeModelOutlivesTheOriginal) {
  const int n = 60'000;
  std::optional<MissionModel> original = ok(many_maneuvers(n));
  ASSERT_EQ(original->maneuvers.size(), static_cast<std::size_t>(n));
  EXPECT_GE(original->maneuvers.capacity() * sizeof(Maneuver), flat_memory::kLargeBlock);
  EXPECT_TRUE(two_mib_aligned(original->maneuvers.data()));
  const MissionModel copy = *original;
  original.reset();
  for (int i = 0; i < n; i += 997) {
    const auto at = static_cast<std::size_t>(i);
    EXPECT_EQ(copy.maneuvers[at].name, "leg_" + std::to_string(i));
    EXPECT_EQ(copy.maneuvers[at].path, "leg_" + std::to_string(i));
    const auto actions = copy.actions_of(copy.maneuvers[at]);
    ASSERT_EQ(actions.size(), 1u);
    EXPECT_EQ(copy.params_of(copy.actions[actions[0]])[0].literal, std::to_string(i) + ".25");
    const auto transitions = copy.transitions_of(copy.maneuvers[at]);
    ASSERT_EQ(transitions.size(), 1u);
    EXPECT_EQ(copy.transitions[transitions[0]].jump.maneuver, i + 1 < n ? at + 1 : kNone);
  }
  EXPECT_EQ(copy.location(copy.maneuvers.back().where),
            (Location{"m.mis", static_cast<std::uint32_t>(n), 1}));
}

}  // namespace
}  // namespace manobra::mission::test
