#pragma once
// Optional record of every executed event, for debugging and golden tests:
// the same scenario and seed give byte-identical CSV.

#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace sitesim::engine {

/// One executed event as seen by a trace sink.
struct TraceEvent {
  double time = 0.0;       ///< simulated time, seconds
  int priority = 0;        ///< the event's priority
  std::uint64_t seq = 0;   ///< insertion sequence number (1-based)
  const char* label = "";  ///< event or process label; valid only during the call
};

/// Receives every executed event, just before its callback runs.
class TraceSink {
 public:
  virtual ~TraceSink() = default;
  /// Called once per executed event, in execution order.
  virtual void on_event(const TraceEvent& event) = 0;
};

/// One executed event as stored: a TraceEvent that owns its label.
struct TraceRecord {
  double time;
  int priority;
  std::uint64_t seq;
  std::string label;
};

/// A trace sink that keeps the records in memory and writes them as CSV
/// `time,priority,seq,label` (time in shortest round-trip form, so it is exact
/// and identical on every platform).
class TraceRecorder final : public TraceSink {
 public:
  void on_event(const TraceEvent& event) override;
  /// The records in execution order.
  const std::vector<TraceRecord>& records() const noexcept { return records_; }
  /// The records, moved out (the recorder is empty afterwards).
  std::vector<TraceRecord> take_records() noexcept { return std::move(records_); }
  /// Writes the header line and one line per record.
  void write_csv(std::ostream& out) const;
  /// The CSV text that write_csv() writes.
  std::string csv() const;

 private:
  std::vector<TraceRecord> records_;
};

}  // namespace sitesim::engine
