// Internal: the files of a load and LFILE. Reads each file once (confined to the mission root
// by the FileSource, within the byte limits), checks an LFILE's path (relative, inside the root,
// no cycle, not nested too deep) and keeps the inclusions as a tree: an element's include chain
// is one index into it, the path from its inclusion up to the top file.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "manobra/mission/loader.h"
#include "manobra/mission/syntax.h"

namespace manobra::mission::lang {

/// A file read; names of the walk view its bytes, kept (or lent) for the whole load.
struct SourceFile {
  std::string text;
  std::string_view view;  ///< `text`, or the source's own bytes when it lends them
  std::string name;       ///< as diagnostics name it
  Index index = 0;        ///< model's files entry
  bool walked = false;
  syntax::ParseLimits limits;  ///< of its first walk, kept for the next ones
};

/// Why a file is not read, reported by the caller (at the element that asked for it).
struct Refusal {
  Code code = Code::LF;
  Location where;
  std::string message;
};

struct Opened {
  SourceFile* file = nullptr;  ///< null: refused, for `refusal`
  Refusal refusal;
};

class IncludeExpander {
 public:
  /// `file_names`: the model's files, one appended per file read.
  IncludeExpander(const FileSource& files, const LoadLimits& limits,
                  std::vector<std::string>& file_names)
      : files_(files), limits_(limits), file_names_(file_names) {}

  /// The top file, `name` in diagnostics: the root of every LFILE path.
  Opened open_top(const std::string& path, const std::string& name);
  /// LFILE="rel" at `here`, in the file being walked: the file (read at its first inclusion),
  /// now entered, so that its elements carry `here` innermost in their chain. leave() ends it.
  Opened enter(std::string_view rel, const Location& here);
  void leave();

  /// The include chain of the file being walked (an index for chain()).
  std::uint32_t chain_id() const { return chain_id_; }
  /// included_from of a diagnostic, made from the tree: innermost first; empty for the top file.
  std::vector<Location> chain(std::uint32_t id) const;

 private:
  Opened read(const std::string& path, const std::string& name, const Location* included_at);

  const FileSource& files_;
  const LoadLimits& limits_;
  std::vector<std::string>& file_names_;
  /// One inclusion: the LFILE element (file, line, column) in the file its parent walks. Node 0
  /// is the top file. 16 bytes an inclusion, whatever the depth and the names.
  struct Inclusion {
    std::uint32_t parent;
    Index file;
    std::uint32_t line, column;
  };
  std::vector<Inclusion> inclusions_{{0, 0, 0, 0}};
  std::uint32_t chain_id_ = 0;           ///< inclusions_ entry of the file being walked
  std::vector<std::string> open_files_;  ///< root-relative paths being read, top first
  std::vector<Index> open_indices_;      ///< their model's files entries
  std::map<std::string, std::unique_ptr<SourceFile>, std::less<>> parsed_;
  std::size_t total_bytes_ = 0;
};

}  // namespace manobra::mission::lang
