// Problem files and dataset indexes: schema, defaults from params.hpp, errors naming the field,
// round trips, and map paths relative to the problem file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "hyposcope/world/map_io.hpp"
#include "hyposcope/problem/problem.hpp"

namespace hyposcope {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

class ProblemIo : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    dir_ = fs::temp_directory_path() /
           ("hyposcope_prob_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::create_directories(dir_ / "maps");
    // A 10 x 8 m Moving AI map at 1 m/cell (origin 0,0) and a 4 x 4 m ROS map at (20, 0).
    std::string mai = "type octile\nheight 8\nwidth 10\nmap\n";
    for (int r = 0; r < 8; ++r) mai += "..........\n";
    std::ofstream(dir_ / "maps" / "a.map") << mai;
    auto ros = CostMap::create(8, 8, 0.5, Pose2{20.0, 0.0, 0.0}).value();
    ros.setCellCost(3, 3, kLethalCost);
    ASSERT_TRUE(writeRosMap(ros, dir_ / "maps" / "b.yaml", "b.pgm").ok());
  }
  void TearDown() override { fs::remove_all(dir_); }

  static json minimal() {
    return json{{"format", "hyposcope-problem"},
                {"version", 1},
                {"name", "minimal"},
                {"maps", {"maps/a.map", "maps/b.yaml"}},
                {"start", {{"x", 1.5}, {"y", 2.5}}},
                {"goal", {{"x", 21.0}, {"y", 3.0}}}};
  }
  Result<Problem> parse(const json& j) { return parseProblem(j.dump(), dir_, "p.json"); }
  Result<Problem> parseText(const std::string& text) { return parseProblem(text, dir_, "p.json"); }
  void expectError(const json& j, ErrorKind kind, const std::string& mention) {
    auto r = parse(j);
    ASSERT_FALSE(r.ok()) << j.dump();
    EXPECT_EQ(r.error().kind, kind) << r.error().describe();
    EXPECT_NE(r.error().message.find("p.json"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find(mention), std::string::npos) << r.error().message;
  }
  fs::path dir_;
};

TEST_F(ProblemIo, MinimalProblemTakesTheDeclaredDefaults) {
  auto p = parse(minimal());
  ASSERT_TRUE(p.ok()) << p.error().describe();
  EXPECT_EQ(p->name, "minimal");
  ASSERT_EQ(p->world.size(), 2u);
  EXPECT_EQ(p->world.at(0).width(), 10);
  EXPECT_EQ(p->world.at(1).origin(), (Pose2{20.0, 0.0, 0.0}));
  EXPECT_EQ(p->mapPaths, (std::vector<std::string>{"maps/a.map", "maps/b.yaml"}));
  EXPECT_EQ(p->start, (StartState{1.5, 2.5, 0.0, 0.0}));
  EXPECT_FALSE(p->goal.heading.has_value());
  EXPECT_EQ(p->vehicle, VehicleParams{});
  EXPECT_EQ(p->lattice, LatticeParams{});
  EXPECT_EQ(p->planner, PlannerParams{});
  // The declared defaults in parameterSpecs() agree with what was applied.
  for (const auto& s : parameterSpecs()) {
    if (s.group == "vehicle" && s.name == "max_speed") {
      EXPECT_DOUBLE_EQ(p->vehicle.maxSpeed, s.defaultValue);
    }
    if (s.group == "planner" && s.name == "unknown_cost") {
      EXPECT_DOUBLE_EQ(p->planner.unknownCost, s.defaultValue);
    }
  }
}

TEST_F(ProblemIo, ReadsEveryField) {
  json j = minimal();
  j["start"] = {{"x", 1.0}, {"y", 1.0}, {"heading", 0.5}, {"speed", 1.0}};
  j["goal"] = {{"x", 8.0},
               {"y", 7.0},
               {"heading", -1.0},
               {"position_tolerance", 0.75},
               {"heading_tolerance", 0.3}};
  j["vehicle"] = {{"length", 2.0},
                  {"width", 1.0},
                  {"max_speed", 3.0},
                  {"max_acceleration", 0.5},
                  {"max_deceleration", 1.5},
                  {"max_lateral_acceleration", 1.2},
                  {"min_turning_radius", 3.0},
                  {"terrain_speed_floor", 0.5}};
  j["lattice"] = {{"spacing", 0.5}, {"speed_levels", {1.0, 2.0}}};
  j["planner"] = {{"mode", "gegrh"},
                  {"time_limit", 2.5},
                  {"initial_epsilon", 3.0},
                  {"epsilon_step", 0.5},
                  {"clock_check_interval", 16},
                  {"unknown_policy", "lethal"},
                  {"unknown_cost", 100},
                  {"reroute_time_share", 0.5},
                  {"reroute_max_expansions", 500},
                  {"failed_reroute_penalty", 30.0}};
  auto p = parse(j);
  ASSERT_TRUE(p.ok()) << p.error().describe();
  EXPECT_EQ(p->start, (StartState{1.0, 1.0, 0.5, 1.0}));
  EXPECT_EQ(p->goal, (GoalRegion{8.0, 7.0, -1.0, 0.75, 0.3}));
  EXPECT_EQ(p->vehicle, (VehicleParams{2.0, 1.0, 3.0, 0.5, 1.5, 1.2, 3.0, 0.5}));
  EXPECT_EQ(p->lattice.spacing, 0.5);
  EXPECT_EQ(p->lattice.speedLevels, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(p->planner.mode, Mode::GEGRH);
  EXPECT_EQ(p->planner.unknownPolicy, UnknownPolicy::Lethal);
  EXPECT_EQ(p->planner.unknownCost, 100);
  EXPECT_EQ(p->planner.clockCheckInterval, 16);
  EXPECT_EQ(p->planner.rerouteMaxExpansions, 500);
  EXPECT_EQ(p->planner.failedReroutePenalty, 30.0);
}

TEST_F(ProblemIo, RoundTripThroughWriteAndRead) {
  auto p = parse(minimal());
  ASSERT_TRUE(p.ok());
  p->goal.heading = 1.25;
  p->start.heading = -0.1;
  p->vehicle.maxSpeed = 3.3;
  p->lattice.speedLevels = {0.7, 1.4, 2.1};
  p->planner.mode = Mode::PEH;
  p->planner.unknownPolicy = UnknownPolicy::Free;
  p->planner.timeLimit = 0.1 + 0.2;  // not exactly representable in short decimal
  ASSERT_TRUE(writeProblem(*p, dir_ / "p.json").ok());
  auto back = readProblem(dir_ / "p.json");
  ASSERT_TRUE(back.ok()) << back.error().describe();
  EXPECT_EQ(back->name, p->name);
  EXPECT_EQ(back->mapPaths, p->mapPaths);
  EXPECT_EQ(back->start, p->start);
  EXPECT_EQ(back->goal, p->goal);
  EXPECT_EQ(back->vehicle, p->vehicle);
  EXPECT_EQ(back->lattice, p->lattice);
  EXPECT_EQ(back->planner, p->planner);
  EXPECT_EQ(back->world.maps(), p->world.maps());
}

TEST_F(ProblemIo, WrittenFileNamesEveryDeclaredParameter) {
  auto p = parse(minimal());
  ASSERT_TRUE(p.ok());
  ASSERT_TRUE(writeProblem(*p, dir_ / "w.json").ok());
  std::ifstream is(dir_ / "w.json");
  const json j = json::parse(is);
  for (const auto& s : parameterSpecs()) {
    // Reverse driving's parameters are written only with lattice.reverse (the next test).
    EXPECT_EQ(j.at(std::string(s.group)).contains(std::string(s.name)), !s.reverseOnly)
        << s.group << "." << s.name;
  }
  for (const char* k : {"mode", "unknown_policy"}) EXPECT_TRUE(j["planner"].contains(k)) << k;
  EXPECT_TRUE(j["lattice"].contains("speed_levels"));
  for (const char* k : {"x", "y", "heading", "speed"}) EXPECT_TRUE(j["start"].contains(k)) << k;
  for (const char* k : {"x", "y", "heading", "position_tolerance", "heading_tolerance"}) {
    EXPECT_TRUE(j["goal"].contains(k)) << k;
  }
  EXPECT_TRUE(j["goal"]["heading"].is_null());
}

TEST_F(ProblemIo, ReverseDrivingRoundTripsAndIsWrittenOnlyWhenOn) {
  json j = minimal();
  j["vehicle"] = {{"max_reverse_speed", 0.8}};
  j["lattice"] = {{"reverse", true}, {"reverse_speed_levels", {0.4, 0.8}}, {"direction_change_cost", 3.5},
                  {"reverse_time_cost", 0.5}};
  auto p = parse(j);
  ASSERT_TRUE(p.ok()) << p.error().describe();
  EXPECT_TRUE(p->lattice.reverse);
  EXPECT_EQ(p->lattice.reverseSpeedLevels, (std::vector<double>{0.4, 0.8}));
  EXPECT_DOUBLE_EQ(p->lattice.directionChangeCost, 3.5);
  EXPECT_DOUBLE_EQ(p->lattice.reverseTimeCost, 0.5);
  EXPECT_DOUBLE_EQ(p->vehicle.maxReverseSpeed, 0.8);
  ASSERT_TRUE(writeProblem(*p, dir_ / "r.json").ok());
  auto back = readProblem(dir_ / "r.json");
  ASSERT_TRUE(back.ok()) << back.error().describe();
  EXPECT_EQ(back->lattice, p->lattice);
  EXPECT_EQ(back->vehicle, p->vehicle);
  const json written = problemToJson(*p, false);
  for (const auto& s : parameterSpecs()) {
    EXPECT_TRUE(written.at(std::string(s.group)).contains(std::string(s.name))) << s.group << "." << s.name;
  }
  // Bad values name their field.
  j["lattice"]["reverse"] = "yes";
  expectError(j, ErrorKind::Invalid, "lattice.reverse");
  j["lattice"]["reverse"] = true;
  j["lattice"]["reverse_speed_levels"] = {1.0, 0.5};
  expectError(j, ErrorKind::Invalid, "lattice.reverse_speed_levels");
}

TEST_F(ProblemIo, MapPathsAreRelativeToTheProblemFile) {
  fs::create_directories(dir_ / "problems");
  json j = minimal();
  j["maps"] = {"../maps/a.map"};
  j["goal"] = {{"x", 5.0}, {"y", 5.0}};
  std::ofstream(dir_ / "problems" / "p.json") << j.dump();
  auto p = readProblem(dir_ / "problems" / "p.json");
  ASSERT_TRUE(p.ok()) << p.error().describe();
  EXPECT_EQ(p->world.size(), 1u);
  j["maps"] = {(dir_ / "maps" / "a.map").string()};  // absolute paths are used as they are
  std::ofstream(dir_ / "problems" / "abs.json") << j.dump();
  EXPECT_TRUE(readProblem(dir_ / "problems" / "abs.json").ok());
}

TEST_F(ProblemIo, StartOrGoalOutsideEveryMap) {
  json j = minimal();
  j["start"] = {{"x", 15.0}, {"y", 2.0}};  // between the two maps
  expectError(j, ErrorKind::Invalid, "start");
  j = minimal();
  j["goal"] = {{"x", -1.0}, {"y", 2.0}};
  expectError(j, ErrorKind::Invalid, "goal");
}

TEST_F(ProblemIo, NanAndInfiniteCoordinatesAreErrors) {
  auto text = parseText(R"({"format":"hyposcope-problem","version":1,"maps":["maps/a.map"],
    "start":{"x":NaN,"y":1},"goal":{"x":1,"y":1}})");
  ASSERT_FALSE(text.ok());
  EXPECT_EQ(text.error().kind, ErrorKind::Parse);
  EXPECT_NE(text.error().message.find("p.json:2:"), std::string::npos) << text.error().message;
  auto big = parseText(R"({"format":"hyposcope-problem","version":1,"maps":["maps/a.map"],
    "start":{"x":1e999,"y":1},"goal":{"x":1,"y":1}})");
  ASSERT_FALSE(big.ok());
  json j = minimal();
  j["start"]["y"] = nullptr;  // what a JSON writer makes of NaN
  expectError(j, ErrorKind::Invalid, "start.y");
  j = minimal();
  j["goal"]["x"] = "3";
  expectError(j, ErrorKind::Invalid, "goal.x");
  // In memory: validateProblem and writeProblem refuse NaN too.
  auto p = parse(minimal());
  ASSERT_TRUE(p.ok());
  p->start.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(validateProblem(*p, "mem").error().message.find("start.x"), std::string::npos);
  EXPECT_FALSE(writeProblem(*p, dir_ / "nan.json").ok());
}

TEST_F(ProblemIo, WrongFormatOrVersion) {
  json j = minimal();
  j["version"] = 2;
  expectError(j, ErrorKind::Version, "version");
  j = minimal();
  j["format"] = "hyposcope-trace";
  expectError(j, ErrorKind::Version, "format");
  j = minimal();
  j.erase("version");
  expectError(j, ErrorKind::Version, "version");
  auto r = parseText("[1, 2]");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::Parse);
}

TEST_F(ProblemIo, UnknownKeysAreErrorsNamingTheKey) {
  json j = minimal();
  j["strat"] = {{"x", 1}};
  expectError(j, ErrorKind::Invalid, "strat");
  j = minimal();
  j["vehicle"] = {{"max_sped", 2.0}};
  expectError(j, ErrorKind::Invalid, "vehicle.max_sped");
  j = minimal();
  j["goal"]["tolerance"] = 1.0;
  expectError(j, ErrorKind::Invalid, "goal.tolerance");
  j = minimal();
  j["planner"] = {{"modes", "sh"}};
  expectError(j, ErrorKind::Invalid, "planner.modes");
}

TEST_F(ProblemIo, OutOfRangeAndMistypedParameters) {
  json j = minimal();
  j["planner"] = {{"unknown_cost", 300}};  // would wrap in a uint8 if not checked first
  expectError(j, ErrorKind::Invalid, "planner.unknown_cost");
  j = minimal();
  j["planner"] = {{"clock_check_interval", 2.5}};
  expectError(j, ErrorKind::Invalid, "planner.clock_check_interval");
  j = minimal();
  j["vehicle"] = {{"max_speed", -1.0}};
  expectError(j, ErrorKind::Invalid, "vehicle.max_speed");
  j = minimal();
  j["planner"] = {{"mode", "fast"}};
  expectError(j, ErrorKind::Invalid, "planner.mode");
  j = minimal();
  j["lattice"] = {{"speed_levels", {2.0, 1.0}}};
  expectError(j, ErrorKind::Invalid, "speed_levels");
  j = minimal();
  j["maps"] = json::array();
  expectError(j, ErrorKind::Invalid, "maps");
  j = minimal();
  j["maps"] = {"maps/missing.map"};
  expectError(j, ErrorKind::Io, "maps[0]");
  j = minimal();
  j.erase("goal");
  expectError(j, ErrorKind::Invalid, "goal");
}

// GEGRH's options: read by name, written back when they differ from the default (and only then,
// so that files written before they existed are written again byte for byte), bad values named.
TEST_F(ProblemIo, GegrhOptionsAreReadWrittenWhenNotDefaultAndChecked) {
  json j = minimal();
  j["planner"] = {{"goal_reroutes", "forward"}, {"revision_scope", "state"}, {"hypothesis_heuristic", "union"}};
  auto p = parse(j);
  ASSERT_TRUE(p.ok()) << p.error().describe();
  EXPECT_EQ(p->planner.goalReroutes, RerouteSearch::Forward);
  EXPECT_EQ(p->planner.revisionScope, RevisionScope::State);
  EXPECT_EQ(p->planner.hypothesisHeuristic, HypothesisHeuristic::Union);
  ASSERT_TRUE(writeProblem(*p, dir_ / "o.json").ok());
  auto back = readProblem(dir_ / "o.json");
  ASSERT_TRUE(back.ok()) << back.error().describe();
  EXPECT_EQ(back->planner, p->planner);

  auto d = parse(minimal());
  ASSERT_TRUE(d.ok());
  // The defaults are the paper's algorithm.
  EXPECT_EQ(d->planner.goalReroutes, RerouteSearch::Forward);
  EXPECT_EQ(d->planner.revisionScope, RevisionScope::State);
  EXPECT_EQ(d->planner.hypothesisHeuristic, HypothesisHeuristic::Union);
  ASSERT_TRUE(writeProblem(*d, dir_ / "d.json").ok());
  std::ifstream is(dir_ / "d.json");
  const json w = json::parse(is);
  for (const char* k : {"goal_reroutes", "revision_scope", "hypothesis_heuristic"}) {
    EXPECT_FALSE(w["planner"].contains(k)) << k;
  }

  for (const char* k : {"goal_reroutes", "revision_scope", "hypothesis_heuristic"}) {
    j = minimal();
    j["planner"] = {{k, "sideways"}};
    expectError(j, ErrorKind::Invalid, std::string("planner.") + k);
    j["planner"] = {{k, 1}};
    expectError(j, ErrorKind::Invalid, std::string("planner.") + k);
  }
}

TEST_F(ProblemIo, DatasetIndexRoundTrip) {
  DatasetIndex index;
  index.name = "tiny";
  index.root = dir_ / "ds";
  index.problems = {dir_ / "ds" / "p000.json", dir_ / "ds" / "sub" / "p001.json"};
  ASSERT_TRUE(writeDatasetIndex(index).ok());
  std::ifstream is(dir_ / "ds" / "index.json");
  const json j = json::parse(is);
  EXPECT_EQ(j["problems"], (json{"p000.json", "sub/p001.json"}));  // relative to the folder
  for (const fs::path& where : {dir_ / "ds", dir_ / "ds" / "index.json"}) {
    auto back = readDatasetIndex(where);
    ASSERT_TRUE(back.ok()) << back.error().describe();
    EXPECT_EQ(back->name, "tiny");
    EXPECT_EQ(back->root, fs::absolute(dir_ / "ds"));
    EXPECT_EQ(back->problems,
              index.problems);  // absolute; missing files are the caller's to report
  }
}

TEST_F(ProblemIo, DatasetIndexErrors) {
  fs::create_directories(dir_ / "ds");
  auto write = [&](const std::string& text) { std::ofstream(dir_ / "ds" / "index.json") << text; };
  write(R"({"format":"hyposcope-dataset","version":3,"name":"x","problems":[]})");
  EXPECT_EQ(readDatasetIndex(dir_ / "ds").error().kind, ErrorKind::Version);
  write(R"({"format":"hyposcope-dataset","version":1,"name":"x","problems":[], "extra": 1})");
  EXPECT_NE(readDatasetIndex(dir_ / "ds").error().message.find("extra"), std::string::npos);
  write(R"({"format":"hyposcope-dataset","version":1,"name":"x","problems":[3]})");
  EXPECT_NE(readDatasetIndex(dir_ / "ds").error().message.find("problems[0]"), std::string::npos);
  write(
      R"({"format":"hyposcope-dataset","version":1,"name":"x","problems":["a.json","./a.json"]})");
  EXPECT_NE(readDatasetIndex(dir_ / "ds").error().message.find("duplicate"), std::string::npos);
  write("{not json");
  EXPECT_EQ(readDatasetIndex(dir_ / "ds").error().kind, ErrorKind::Parse);
  EXPECT_EQ(readDatasetIndex(dir_ / "nowhere").error().kind, ErrorKind::Io);
}

}  // namespace
}  // namespace hyposcope
