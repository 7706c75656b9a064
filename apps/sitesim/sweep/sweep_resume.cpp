#include "sweep_resume.h"

#include "console_text.h"
#include "merge_runs.h"

#include <filesystem>
#include <iostream>
#include <optional>
#include <stdexcept>

namespace sitesim::cli {

namespace {

// The record of run i at `path` when it is complete; nullopt (named on
// stderr) when it is damaged or holds another run. Throws when it belongs to
// another sweep.
std::optional<RunRecord> complete_record(const std::string& path, std::size_t i,
                                         const SweepFingerprint& fingerprint,
                                         const std::string& dir, std::string& text) {
  RunRecord r;
  try {
    text = read_record_text(path);
    r = parse_record(text, path);
  } catch (const std::runtime_error& e) {
    // Atomic writes leave no partial record; this one was damaged or edited.
    std::cerr << "sitesim sweep: " << console_text(e.what()) << "; running run " << i << " again\n";
    return std::nullopt;
  }
  if (const std::string why = fingerprint_mismatch(r.fingerprint, path, fingerprint, "this sweep");
      !why.empty())
    throw std::runtime_error(
        "cannot resume into " + dir + ": " + why +
        "; resume with the sweep's own options or choose another output directory");
  if (r.index != i) {
    std::cerr << "sitesim sweep: " << console_text(path) << " holds run " << r.index
              << "; running run " << i << " again\n";
    return std::nullopt;
  }
  return r;
}

}  // namespace

ResumeState find_complete_records(const std::string& dir, const SweepFingerprint& fingerprint,
                                  const std::vector<std::size_t>& wanted) {
  namespace fs = std::filesystem;
  ResumeState state;
  for (std::size_t i : wanted) {
    const std::string path = (fs::path(dir) / run_file_name(i)).string();
    std::error_code ec;
    std::string text;
    std::optional<RunRecord> r;
    if (fs::exists(fs::symlink_status(path, ec)))
      r = complete_record(path, i, fingerprint, dir, text);
    if (!r) {
      state.todo.push_back(i);
      continue;
    }
    state.texts.push_back(std::move(text));
    state.kept.push_back(std::move(*r));
  }
  return state;
}

}  // namespace sitesim::cli
