// The model's accessors and its text store.
#include "manobra/mission/model.h"

#include <algorithm>
#include <cstring>

#include "text_store.h"

namespace manobra::mission {

TextStore::~TextStore() {
  for (const Chunk& c : chunks_) flat_memory::release(c.bytes, c.size);
}

char* TextStore::room(std::size_t n) {
  if (n > left_) {
    const bool own = n > next_size_ / 4;  // a long text gets a chunk of its own
    const std::size_t size = own ? n : next_size_;
    chunks_.reserve(chunks_.size() + 1);  // so that push_back cannot throw and leak the chunk
    chunks_.push_back({static_cast<char*>(flat_memory::allocate(size)), size});
    if (own) return chunks_.back().bytes;
    next_ = chunks_.back().bytes;
    left_ = size;
    next_size_ = std::min(next_size_ * 2, kLastChunk);
  }
  char* at = next_;
  next_ += n;
  left_ -= n;
  return at;
}

std::string_view TextStore::add(std::string_view s) {
  if (s.empty()) return {};
  char* at = room(s.size());
  std::memcpy(at, s.data(), s.size());
  return {at, s.size()};
}

std::string_view TextStore::join(std::string_view a, char sep, std::string_view b) {
  char* at = room(a.size() + 1 + b.size());
  if (!a.empty()) std::memcpy(at, a.data(), a.size());  // an empty view may hold no pointer
  at[a.size()] = sep;
  if (!b.empty()) std::memcpy(at + a.size() + 1, b.data(), b.size());
  return {at, a.size() + 1 + b.size()};
}

std::optional<Index> MissionModel::find_variable(std::string_view name) const {
  for (std::size_t i = 0; i < variables.size(); ++i)
    if (variables[i].name == name) return static_cast<Index>(i);
  return std::nullopt;
}

Location MissionModel::location(const SourceRef& r) const {
  return {r.file < files.size() ? files[r.file] : std::string(), r.line, r.column};
}

namespace {
template <class T>
const T& empty_function() {
  static const T none;
  return none;
}
}  // namespace

const ActionFactory& MissionModel::factory_of(const ActionNode& a) const {
  return a.kind < action_kinds.size() ? action_kinds[a.kind].factory
                                      : empty_function<ActionFactory>();
}

const ConditionFactory& MissionModel::factory_of(const TransitionNode& t) const {
  return t.kind < transition_kinds.size() ? transition_kinds[t.kind].factory
                                          : empty_function<ConditionFactory>();
}

const ExecuteFunction& MissionModel::execute_of(const TransitionNode& t) const {
  return t.kind < transition_kinds.size() ? transition_kinds[t.kind].execute
                                          : empty_function<ExecuteFunction>();
}

}  // namespace manobra::mission
