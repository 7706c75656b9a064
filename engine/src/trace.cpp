#include "sitesim/engine/trace.h"

#include <charconv>
#include <sstream>

namespace sitesim::engine {

void TraceRecorder::on_event(const TraceEvent& event) {
  records_.push_back(TraceRecord{event.time, event.priority, event.seq, event.label});
}

void TraceRecorder::write_csv(std::ostream& out) const {
  out << "time,priority,seq,label\n";
  char buffer[64];
  for (const TraceRecord& r : records_) {
    // Shortest round-trip form: exact, and independent of locale and iostream state.
    const auto res = std::to_chars(buffer, buffer + sizeof buffer, r.time);
    out.write(buffer, res.ptr - buffer);
    out << ',' << r.priority << ',' << r.seq << ',' << r.label << '\n';
  }
}

std::string TraceRecorder::csv() const {
  std::ostringstream out;
  write_csv(out);
  return out.str();
}

}  // namespace sitesim::engine
