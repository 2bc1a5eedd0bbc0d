// The gltape subcommands. Each lives in its own cmd_*.cpp and parses its own
// options; exit statuses follow the issues: 0 ok, 1 differences/unfaithful,
// 2 usage errors and missing files, 3 unreadable or corrupt traces.
#pragma once

namespace gltape::cli {

int cmd_info(int argc, char** argv);
int cmd_dump(int argc, char** argv);
int cmd_capture(int argc, char** argv);
int cmd_replay(int argc, char** argv);
int cmd_compare(int argc, char** argv);
int cmd_report(int argc, char** argv);
int cmd_history(int argc, char** argv);
int cmd_view(int argc, char** argv);
int cmd_import(int argc, char** argv);

inline constexpr int kExitOk = 0;
inline constexpr int kExitDiffer = 1;
inline constexpr int kExitUsage = 2;
inline constexpr int kExitBadTrace = 3;

}  // namespace gltape::cli
