// Trace: the in-memory model and the summaries computed once when it is built.
#include "hyposcope/trace/trace.hpp"

#include "trace/trace_upgrade.hpp"

namespace hyposcope {

Trace Trace::fromEvents(nlohmann::json metadata, std::vector<Event> events) {
  Trace t;
  t.metadata_ = std::move(metadata);
  t.events_ = std::move(events);
  t.index(0);
  return t;
}

void Trace::append(std::span<const Event> events) {
  const std::size_t from = events_.size();
  events_.insert(events_.end(), events.begin(), events.end());
  index(from);
}

Result<Trace> Trace::fromFile(const TraceFile& file) {
  auto events = file.readAll();
  if (!events) return events.error();
  if (file.formatVersion() < 3) {
    trace_detail::TraceUpgrader upgrade;
    for (Event& e : *events) upgrade.apply(e);
  }
  Trace t = fromEvents(file.metadata(), std::move(*events));
  t.origin_.source = file.name();
  t.origin_.formatVersion = file.formatVersion();
  t.origin_.writer = file.writer();
  t.origin_.recovered = file.recovered();
  t.origin_.recoveryMessage = file.recoveryMessage();
  t.origin_.bookmarks = file.bookmarks();
  return t;
}

Result<Trace> Trace::load(const std::filesystem::path& path) {
  auto file = TraceFile::open(path);
  if (!file) return file.error();
  return fromFile(*file);
}

// Summaries of events [from, size()), added to those of the events before.
void Trace::index(std::size_t from) {
  if (contexts_.empty()) {
    contexts_.push_back(TraceContext{});
    slot_[0] = 0;
  }
  contexts_[0].end = events_.size();
  auto contextFor = [&](ContextId id, std::size_t i) -> TraceContext& {
    auto [it, inserted] = slot_.try_emplace(id, contexts_.size());
    if (inserted) {
      TraceContext c;
      c.id = id;
      c.begin = i;
      c.end = i + 1;
      c.startTime = events_[i].time;
      contexts_.push_back(c);
    }
    return contexts_[it->second];
  };
  for (std::size_t i = from; i < events_.size(); ++i) {
    const Event& e = events_[i];
    ++kindCounts_[e.payload.index()];
    TraceContext& own = contextFor(e.context, i);
    ++own.eventCount;
    own.end = std::max<std::uint64_t>(own.end, i + 1);
    own.endTime = std::max(own.endTime, e.time);
    if (const auto* s = std::get_if<RerouteStarted>(&e.payload)) {
      TraceContext& c = contextFor(s->rerouteContext, i);
      c.hypothesis = s->hypothesis;
      c.parent = e.context;
      c.begin = std::min<std::uint64_t>(c.begin, i);
      c.startTime = e.time;
    } else if (const auto* f = std::get_if<RerouteFinished>(&e.payload)) {
      TraceContext& c = contextFor(f->rerouteContext, i);
      c.end = std::max<std::uint64_t>(c.end, i + 1);
      c.endTime = std::max(c.endTime, e.time);
      c.finished = true;
      c.success = f->success;
    } else if (std::holds_alternative<SolutionImproved>(e.payload)) {
      finalSolution_ = i;
    } else if (const auto* sf = std::get_if<SearchFinished>(&e.payload)) {
      if (e.context == 0) {
        finished_ = i;
        contexts_[0].finished = true;
        contexts_[0].success = sf->solved;
      }
    }
  }
  if (!events_.empty()) contexts_[0].endTime = events_.back().time;
}

const TraceContext* Trace::context(ContextId id) const {
  for (const auto& c : contexts_) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

double Trace::duration() const { return events_.empty() ? 0.0 : events_.back().time; }

const SolutionImproved* Trace::finalSolution() const {
  return finalSolution_ ? std::get_if<SolutionImproved>(&events_[*finalSolution_].payload) : nullptr;
}

const SearchFinished* Trace::searchFinished() const {
  return finished_ ? std::get_if<SearchFinished>(&events_[*finished_].payload) : nullptr;
}

std::optional<FinishReason> Trace::finishReason() const {
  if (const auto* f = searchFinished()) return f->reason;
  return std::nullopt;
}

}  // namespace hyposcope
