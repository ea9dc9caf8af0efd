#pragma once
// Resource limits on every input (docs/formats.md, "Limits"). Each is far above what a real
// study needs and each is checked before the structure it guards is built, so a file a fuzzer or
// a slip of the keyboard produced is refused quickly and with a message instead of exhausting
// memory or the stack.

#include <cstdint>

namespace relayfleet::io {

/// The most bytes read from one kind of text file, and how the file is named in the message.
struct FileLimit {
  const char* what = "an input file";  // "a world file", "a scenario", ...
  std::uint64_t max_bytes = 0;         // bytes
};

inline constexpr std::uint64_t kMiB = std::uint64_t{1} << 20;

// File sizes, refused from the file's size before it is read.
inline constexpr FileLimit kAnyFileLimit{"an input file", 256 * kMiB};
inline constexpr FileLimit kWorldFileLimit{"a world file", 16 * kMiB};
inline constexpr FileLimit kConfigFileLimit{"a run or batch configuration", 16 * kMiB};
inline constexpr FileLimit kScenarioFileLimit{"a scenario", 64 * kMiB};
inline constexpr FileLimit kPlanFileLimit{"a plan", 512 * kMiB};
inline constexpr FileLimit kSummaryFileLimit{"a summary", 16 * kMiB};
inline constexpr FileLimit kCvrplibFileLimit{"a CVRPLIB file", 64 * kMiB};
inline constexpr FileLimit kPdptFileLimit{"a PDPT file", 64 * kMiB};
inline constexpr FileLimit kJournalFileLimit{"a results journal", 4096 * kMiB};
inline constexpr FileLimit kGridMapFileLimit{"a grid map", 64 * kMiB};

/// A simulation log is read as a stream, one line at a time, so it has no file size limit; a
/// single line longer than this is refused (a pose line of 10,000 robots is about 0.4 MiB).
inline constexpr std::uint64_t kMaxJsonLineBytes = 64 * kMiB;

/// Nesting of lists and mappings in JSON and YAML (relayfleet's formats nest at most 7 deep).
inline constexpr int kMaxNestingDepth = 64;
/// Nodes that YAML aliases (*name) may copy in one document, counted with their descendants.
inline constexpr std::uint64_t kMaxAliasNodes = 100000;
/// Bytes of one string value (a key, a name, a label, a description).
inline constexpr std::uint64_t kMaxStringBytes = 1 * kMiB;

// Counts, checked on the list's length before its elements are read.
inline constexpr long long kMaxGoals = 200000;
inline constexpr long long kMaxRobots = 10000;
inline constexpr long long kMaxRelays = 200000;
inline constexpr long long kMaxActions = 1000000;  // summed over a plan's timelines
inline constexpr long long kMaxPolygonVertices = 10000;
inline constexpr long long kMaxZones = 10000;
/// Obstacles of a world or scenario (listed polygons and a map's rectangles together).
inline constexpr long long kMaxObstacles = 100000;
/// Rows and columns of a grid map, each; a map holds at most kMaxMapCells cells.
inline constexpr long long kMaxMapSide = 100000;
inline constexpr long long kMaxMapCells = 50000000;
inline constexpr long long kMaxCapacity = 1000000000;  // packages a robot carries at once
/// Any list of points (a pose line, a plan's relays, ...), the largest count above.
inline constexpr long long kMaxPointList = kMaxGoals;

/// |x| and |y| of every point read from a file, m. A workspace is therefore at most 2e7 m
/// across, and its extent is checked against kMaxExtent.
inline constexpr double kMaxCoordinate = 1e7;
/// Width, height and diameter of a workspace, m.
inline constexpr double kMaxExtent = 1e7;
/// Robot speed, m/s, and service time, s. With the bounds above they keep every derived time
/// finite: a leg takes at most 2e7 m / 1e-6 m/s = 2e13 s, a plan at most 1e6 actions of them.
inline constexpr double kMinSpeed = 1e-6;
inline constexpr double kMaxSpeed = 1e6;
inline constexpr double kMaxServiceTime = 1e9;

}  // namespace relayfleet::io
