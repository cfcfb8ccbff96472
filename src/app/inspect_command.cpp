#include <cstdio>
#include <iostream>

#include "app/commands.h"
#include "app/progress_line.h"
#include "app/rig_json.h"
#include "session/inspect_report.h"
#include "session/rig_source.h"

namespace app {

using session::format_text;
using session::InspectReport;
using session::load_source;
using session::make_inspect_report;

int report_load_failure(const std::string& source, const std::string& reason) {
  std::fprintf(stderr, "rigscope: cannot load '%s': %s\n", source.c_str(), reason.c_str());
  return kExitBadInput;
}

int fail(const std::string& message) {
  std::fprintf(stderr, "rigscope: %s\n", message.c_str());
  return kExitBadInput;
}

int run_inspect(const InspectArgs& args) {
  const io::LoadResult loaded = load_source(args.source);
  if (!loaded.ok()) return report_load_failure(args.source, loaded.error);
  // Every per-vertex scheme and the file's, and the solving ones with --solve (a slow one with its
  // progress line on a terminal); the others' rows say they were not computed.
  InspectReport report = make_inspect_report(*loaded.rig, args.candidates, false);
  const std::shared_ptr<const session::AuthoredReference> reference = session::make_authored_reference(*loaded.rig);
  for (const rig::SchemeInfo& scheme : rig::schemes()) {
    if (scheme.work == rig::SchemeWork::kGlobalSolve && !args.solve) continue;
    rig::SchemeProgress progress;
    ProgressLine line(scheme.id, &progress);
    session::compute_scheme_report(&report, scheme.id, reference.get(), &progress);
  }
  if (args.json) {
    // Names that are not UTF-8 (some files carry Latin-1) print as U+FFFD instead of throwing.
    std::cout << to_json(report).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  } else {
    std::cout << format_text(report);
  }
  return kExitOk;
}

}  // namespace app
