// Events to JSON and back. Encoders are one lambda per alternative (no catch-all); decoders are
// one overload per alternative, selected by kind index, so a new kind fails to compile here.
#include "hyposcope/base/overloaded.hpp"
#include "hyposcope/trace/trace_json.hpp"

#include <array>
#include <cmath>
#include <string>
#include <utility>

namespace hyposcope {
namespace {

using nlohmann::json;

json num(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
  return v;
}
json costs(const std::vector<double>& v) {
  json out = json::array();
  for (double c : v) out.push_back(num(c));
  return out;
}
json nodeJson(NodeId n) { return n == kNoNode ? json(nullptr) : json(n); }
json stateJson(const LatticeState& s) { return {{"x", s.x}, {"y", s.y}, {"heading", s.heading}, {"speed", s.speed}}; }
template <class T>
json nodes(const std::vector<T>& v) {
  json a = json::array();
  for (NodeId n : v) a.push_back(nodeJson(n));
  return a;
}

json payloadJson(const EventPayload& payload) {
  return std::visit(
      Overloaded{
          [](const SearchStarted& p) -> json {
            return {{"mode", modeName(p.mode)}, {"hypotheses", p.hypotheses}, {"startNode", nodeJson(p.startNode)},
                    {"start", stateJson(p.start)}, {"epsilon", num(p.epsilon)}, {"timeLimit", num(p.timeLimit)}};
          },
          [](const IterationStarted& p) -> json { return {{"iteration", p.iteration}, {"epsilon", num(p.epsilon)}}; },
          [](const NodeExpanded& p) -> json { return {{"node", nodeJson(p.node)}, {"g", num(p.g)}, {"h", num(p.h)}}; },
          [](const EdgeGenerated& p) -> json {
            return {{"from", nodeJson(p.from)}, {"to", nodeJson(p.to)}, {"toState", stateJson(p.toState)},
                    {"primitive", p.primitive}, {"validityMask", p.validityMask},
                    {"verdict", edgeVerdictName(p.verdict)}, {"cost", num(p.cost)}};
          },
          [](const NodeCostImproved& p) -> json {
            return {{"node", nodeJson(p.node)},   {"parent", nodeJson(p.parent)}, {"primitive", p.primitive},
                    {"g", num(p.g)},             {"h", num(p.h)},                {"inOpen", p.inOpen},
                    {"perHypothesis", costs(p.perHypothesis)}};
          },
          [](const GoalReached& p) -> json {
            return {{"node", nodeJson(p.node)}, {"g", num(p.g)}, {"outcome", goalOutcomeName(p.outcome)}};
          },
          [](const DivergenceFound& p) -> json {
            return {{"goalNode", nodeJson(p.goalNode)}, {"hypothesis", p.hypothesis},
                    {"divergenceNode", nodeJson(p.divergenceNode)}};
          },
          [](const RerouteStarted& p) -> json {
            return {{"rerouteContext", p.rerouteContext}, {"hypothesis", p.hypothesis}, {"from", nodeJson(p.from)},
                    {"target", nodeJson(p.target)}, {"maxExpansions", p.maxExpansions},
                    {"timeBudget", num(p.timeBudget)}};
          },
          [](const RerouteFinished& p) -> json {
            json traj = json::array();
            for (const auto& t : p.trajectory) {
              traj.push_back({{"x", num(t.x)}, {"y", num(t.y)}, {"heading", num(t.heading)}, {"speed", num(t.speed)}});
            }
            return {{"rerouteContext", p.rerouteContext}, {"success", p.success}, {"cost", num(p.cost)},
                    {"expansions", p.expansions}, {"trajectory", std::move(traj)}};
          },
          [](const GoalEdgeCostUpdated& p) -> json {
            json costs = json::array();
            for (double c : p.perHypothesisCost) costs.push_back(num(c));
            return {{"goalNode", nodeJson(p.goalNode)}, {"perHypothesisCost", std::move(costs)}, {"cost", num(p.cost)},
                    {"candidate", nodeJson(p.candidate)}};
          },
          [](const GraphRevised& p) -> json {
            return {{"goalNode", nodeJson(p.goalNode)}, {"divergenceNode", nodeJson(p.divergenceNode)},
                    {"newParent", nodeJson(p.newParent)}, {"removed", nodes(p.removed)}};
          },
          [](const SolutionImproved& p) -> json {
            return {{"cost", num(p.cost)}, {"primaryDuration", num(p.primaryDuration)}, {"epsilon", num(p.epsilon)},
                    {"path", nodes(p.path)}};
          },
          [](const SearchFinished& p) -> json {
            return {{"reason", finishReasonName(p.reason)}, {"expansions", p.expansions},
                    {"planningTime", num(p.planningTime)}, {"epsilon", num(p.epsilon)}, {"solved", p.solved}};
          },
      },
      payload);
}

// Reads typed fields from one JSON object; the first problem is kept and later reads return zeros.
class Fields {
 public:
  explicit Fields(const json& j, std::string where) : j_(j), where_(std::move(where)) {
    if (!j_.is_object()) fail("", "an object");
  }
  [[nodiscard]] const std::string& error() const { return error_; }

  const json* get(const char* key) {
    if (!error_.empty() || !j_.is_object()) return nullptr;
    auto it = j_.find(key);
    if (it == j_.end()) {
      fail(key, "present");
      return nullptr;
    }
    return &*it;
  }
  double f64(const char* key) {
    const json* v = get(key);
    if (!v) return 0.0;
    if (v->is_number()) return v->get<double>();
    if (v->is_string()) {
      const auto& s = v->get_ref<const std::string&>();
      if (s == "NaN") return std::nan("");
      if (s == "Infinity") return HUGE_VAL;
      if (s == "-Infinity") return -HUGE_VAL;
    }
    fail(key, "a number, \"NaN\", \"Infinity\" or \"-Infinity\"");
    return 0.0;
  }
  template <class T>
  T integer(const char* key) {
    const json* v = get(key);
    if (!v) return T{};
    if (v->is_number_integer()) {
      if constexpr (std::is_signed_v<T>) {
        if (v->is_number_unsigned() && v->get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<T>::max())) {
          fail(key, "in range");
          return T{};
        }
        const auto x = v->get<std::int64_t>();
        if (x >= std::numeric_limits<T>::min() && x <= std::numeric_limits<T>::max()) return static_cast<T>(x);
      } else if (v->is_number_unsigned()) {
        const auto x = v->get<std::uint64_t>();
        if (x <= std::numeric_limits<T>::max()) return static_cast<T>(x);
      }
    }
    fail(key, "an integer in range");
    return T{};
  }
  NodeId node(const char* key) {
    const json* v = get(key);
    if (v && v->is_null()) return kNoNode;
    return v ? integer<NodeId>(key) : 0;
  }
  bool boolean(const char* key) {
    const json* v = get(key);
    if (v && v->is_boolean()) return v->get<bool>();
    if (v) fail(key, "true or false");
    return false;
  }
  template <class E, std::size_t N>
  E name(const char* key, const std::array<E, N>& all, std::string_view (*nameOf)(E)) {
    const json* v = get(key);
    if (!v) return all[0];
    if (v->is_string()) {
      for (E e : all) {
        if (nameOf(e) == v->get_ref<const std::string&>()) return e;
      }
    }
    fail(key, "a known name");
    return all[0];
  }
  LatticeState state(const char* key) {
    LatticeState s;
    const json* v = get(key);
    if (!v) return s;
    Fields f(*v, where_ + "." + key);
    s.x = f.integer<std::int32_t>("x");
    s.y = f.integer<std::int32_t>("y");
    s.heading = f.integer<std::uint8_t>("heading");
    s.speed = f.integer<std::uint8_t>("speed");
    absorb(f);
    return s;
  }
  // Calls fn(element) for each element of an array field.
  template <class Fn>
  void array(const char* key, Fn fn) {
    const json* v = get(key);
    if (!v) return;
    if (!v->is_array()) return fail(key, "an array");
    for (const json& e : *v) {
      if (!error_.empty()) return;
      fn(e);
    }
  }
  void absorb(const Fields& inner) {
    if (error_.empty()) error_ = inner.error_;
  }
  void fail(const std::string& key, const std::string& expected) {
    if (error_.empty()) error_ = where_ + (key.empty() ? "" : "." + key) + ": expected " + expected;
  }

 private:
  const json& j_;
  std::string where_;
  std::string error_;
};

constexpr std::array kModes{Mode::SH, Mode::VEH, Mode::PEH, Mode::GEH, Mode::GEGRH};
constexpr std::array kVerdicts{EdgeVerdict::Kept,          EdgeVerdict::NotImproving, EdgeVerdict::InvalidInMode,
                               EdgeVerdict::Kinodynamic,   EdgeVerdict::OutsideMap,   EdgeVerdict::TargetInvalid};
constexpr std::array kOutcomes{GoalOutcome::Accepted, GoalOutcome::Evaluate};
constexpr std::array kReasons{FinishReason::Optimal, FinishReason::TimeLimit, FinishReason::Exhausted,
                              FinishReason::Cancelled, FinishReason::Invalid};

void fromJson(Fields& f, SearchStarted& p) {
  p.mode = f.name("mode", kModes, &modeName);
  p.hypotheses = f.integer<std::uint32_t>("hypotheses");
  p.startNode = f.node("startNode");
  p.start = f.state("start");
  p.epsilon = f.f64("epsilon");
  p.timeLimit = f.f64("timeLimit");
}
void fromJson(Fields& f, IterationStarted& p) {
  p.iteration = f.integer<std::uint32_t>("iteration");
  p.epsilon = f.f64("epsilon");
}
void fromJson(Fields& f, NodeExpanded& p) {
  p.node = f.node("node");
  p.g = f.f64("g");
  p.h = f.f64("h");
}
void fromJson(Fields& f, EdgeGenerated& p) {
  p.from = f.node("from");
  p.to = f.node("to");
  p.toState = f.state("toState");
  p.primitive = f.integer<std::uint16_t>("primitive");
  p.validityMask = f.integer<std::uint32_t>("validityMask");
  p.verdict = f.name("verdict", kVerdicts, &edgeVerdictName);
  p.cost = f.f64("cost");
}
void fromJson(Fields& f, NodeCostImproved& p) {
  p.node = f.node("node");
  p.parent = f.node("parent");
  p.primitive = f.integer<std::uint16_t>("primitive");
  p.g = f.f64("g");
  p.h = f.f64("h");
  p.inOpen = f.boolean("inOpen");
  f.array("perHypothesis", [&](const json& e) {
    const json wrapped{{"g", e}};
    Fields one(wrapped, "perHypothesis[]");
    p.perHypothesis.push_back(one.f64("g"));
    f.absorb(one);
  });
}
void fromJson(Fields& f, GoalReached& p) {
  p.node = f.node("node");
  p.g = f.f64("g");
  p.outcome = f.name("outcome", kOutcomes, &goalOutcomeName);
}
void fromJson(Fields& f, DivergenceFound& p) {
  p.goalNode = f.node("goalNode");
  p.hypothesis = f.integer<std::uint32_t>("hypothesis");
  p.divergenceNode = f.node("divergenceNode");
}
void fromJson(Fields& f, RerouteStarted& p) {
  p.rerouteContext = f.integer<ContextId>("rerouteContext");
  p.hypothesis = f.integer<std::uint32_t>("hypothesis");
  p.from = f.node("from");
  p.target = f.node("target");
  p.maxExpansions = f.integer<std::int64_t>("maxExpansions");
  p.timeBudget = f.f64("timeBudget");
}
void fromJson(Fields& f, RerouteFinished& p) {
  p.rerouteContext = f.integer<ContextId>("rerouteContext");
  p.success = f.boolean("success");
  p.cost = f.f64("cost");
  p.expansions = f.integer<std::uint64_t>("expansions");
  f.array("trajectory", [&](const json& e) {
    Fields t(e, "trajectory[]");
    p.trajectory.push_back({static_cast<float>(t.f64("x")), static_cast<float>(t.f64("y")),
                            static_cast<float>(t.f64("heading")), static_cast<float>(t.f64("speed"))});
    f.absorb(t);
  });
}
void fromJson(Fields& f, GoalEdgeCostUpdated& p) {
  p.goalNode = f.node("goalNode");
  f.array("perHypothesisCost", [&](const json& e) {
    const json wrapped{{"c", e}};
    Fields one(wrapped, "perHypothesisCost[]");
    p.perHypothesisCost.push_back(one.f64("c"));
    f.absorb(one);
  });
  p.cost = f.f64("cost");
  p.candidate = f.node("candidate");
}
void nodeArray(Fields& f, const char* key, std::vector<NodeId>& out) {
  f.array(key, [&](const json& e) {
    const json wrapped{{"n", e}};
    Fields one(wrapped, key);
    out.push_back(one.node("n"));
    f.absorb(one);
  });
}
void fromJson(Fields& f, GraphRevised& p) {
  p.goalNode = f.node("goalNode");
  p.divergenceNode = f.node("divergenceNode");
  p.newParent = f.node("newParent");
  nodeArray(f, "removed", p.removed);
}
void fromJson(Fields& f, SolutionImproved& p) {
  p.cost = f.f64("cost");
  p.primaryDuration = f.f64("primaryDuration");
  p.epsilon = f.f64("epsilon");
  nodeArray(f, "path", p.path);
}
void fromJson(Fields& f, SearchFinished& p) {
  p.reason = f.name("reason", kReasons, &finishReasonName);
  p.expansions = f.integer<std::uint64_t>("expansions");
  p.planningTime = f.f64("planningTime");
  p.epsilon = f.f64("epsilon");
  p.solved = f.boolean("solved");
}

template <std::size_t I>
EventPayload alternativeFromJson(Fields& f) {
  std::variant_alternative_t<I, EventPayload> p;
  fromJson(f, p);
  return EventPayload{std::in_place_index<I>, std::move(p)};
}
using FromJson = EventPayload (*)(Fields&);
template <std::size_t... I>
constexpr std::array<FromJson, sizeof...(I)> makeFromJson(std::index_sequence<I...>) {
  return {&alternativeFromJson<I>...};
}
constexpr auto kFromJson = makeFromJson(std::make_index_sequence<kEventKindCount>{});

}  // namespace

json eventToJson(const Event& event) {
  return {{"seq", event.seq}, {"kind", eventKindName(event.payload)}, {"context", event.context},
          {"time", num(event.time)}, {"data", payloadJson(event.payload)}};
}

Result<Event> eventFromJson(const json& j) {
  Fields f(j, "event");
  Event e;
  e.seq = f.integer<std::uint64_t>("seq");
  e.context = f.integer<ContextId>("context");
  e.time = f.f64("time");
  std::optional<std::size_t> kind;
  if (const json* k = f.get("kind"); k && k->is_string()) kind = eventKindIndex(k->get_ref<const std::string&>());
  if (!kind) f.fail("kind", "a known event kind");
  if (const json* data = f.get("data"); data && kind) {
    Fields d(*data, "event.data");
    e.payload = kFromJson[*kind](d);
    f.absorb(d);
  }
  if (!f.error().empty()) return makeError(ErrorKind::Parse, f.error());
  return e;
}

std::optional<std::size_t> eventKindIndex(std::string_view name) {
  for (std::size_t i = 0; i < kEventKindCount; ++i) {
    if (kEventKindNames[i] == name) return i;
  }
  return std::nullopt;
}

Result<std::bitset<kEventKindCount>> parseEventKinds(std::string_view list) {
  std::bitset<kEventKindCount> set;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string_view name = list.substr(start, comma - start);
    if (!name.empty()) {
      auto k = eventKindIndex(name);
      if (!k) {
        std::string known;
        for (auto n : kEventKindNames) known += (known.empty() ? "" : ", ") + std::string(n);
        return makeError(ErrorKind::Invalid, "unknown event kind '" + std::string(name) + "' (known: " + known + ")");
      }
      set.set(*k);
    }
    start = comma + 1;
  }
  if (set.none()) return makeError(ErrorKind::Invalid, "no event kinds given");
  return set;
}

}  // namespace hyposcope
