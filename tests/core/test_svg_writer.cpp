#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <memory>
#include <sstream>

#include "hyposcope/scene/svg_writer.hpp"

namespace hyposcope {
namespace {

// ---- A minimal XML well-formedness checker and tree (enough for what writeSvg emits) ----------

struct XmlNode {
  std::string name;
  std::map<std::string, std::string> attrs;
  std::vector<std::unique_ptr<XmlNode>> children;
  std::string text;
};

class XmlParser {
 public:
  explicit XmlParser(const std::string& s) : s_(s) {}
  // Throws std::runtime_error with the offset on the first well-formedness error.
  std::unique_ptr<XmlNode> parseDocument() {
    skipSpace();
    if (s_.compare(i_, 5, "<?xml") == 0) {
      const auto end = s_.find("?>", i_);
      if (end == std::string::npos) fail("unterminated XML declaration");
      i_ = end + 2;
    }
    skipMisc();
    auto root = parseElement();
    skipMisc();
    if (i_ != s_.size()) fail("content after the root element");
    return root;
  }

 private:
  [[noreturn]] void fail(const std::string& why) {
    throw std::runtime_error(why + " at offset " + std::to_string(i_));
  }
  void skipSpace() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  void skipMisc() {
    for (;;) {
      skipSpace();
      if (s_.compare(i_, 4, "<!--") == 0) {
        const auto end = s_.find("-->", i_);
        if (end == std::string::npos) fail("unterminated comment");
        i_ = end + 3;
      } else {
        return;
      }
    }
  }
  std::string parseName() {
    const std::size_t b = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '-' || s_[i_] == '_' ||
                              s_[i_] == ':' || s_[i_] == '.'))
      ++i_;
    if (b == i_) fail("expected a name");
    return s_.substr(b, i_ - b);
  }
  std::string decode(const std::string& raw) {
    std::string out;
    for (std::size_t k = 0; k < raw.size(); ++k) {
      if (raw[k] == '<') fail("'<' in text or attribute");
      if (raw[k] != '&') {
        out += raw[k];
        continue;
      }
      const auto semi = raw.find(';', k);
      if (semi == std::string::npos) fail("unterminated entity");
      const std::string ent = raw.substr(k + 1, semi - k - 1);
      static const std::map<std::string, char> kEntities{{"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}};
      const auto it = kEntities.find(ent);
      if (it == kEntities.end()) fail("unknown entity &" + ent + ";");
      out += it->second;
      k = semi;
    }
    return out;
  }
  std::unique_ptr<XmlNode> parseElement() {
    if (i_ >= s_.size() || s_[i_] != '<') fail("expected '<'");
    ++i_;
    auto node = std::make_unique<XmlNode>();
    node->name = parseName();
    for (;;) {
      skipSpace();
      if (i_ >= s_.size()) fail("unterminated start tag");
      if (s_.compare(i_, 2, "/>") == 0) {
        i_ += 2;
        return node;
      }
      if (s_[i_] == '>') {
        ++i_;
        break;
      }
      const std::string key = parseName();
      skipSpace();
      if (i_ >= s_.size() || s_[i_] != '=') fail("expected '=' after attribute " + key);
      ++i_;
      skipSpace();
      const char q = i_ < s_.size() ? s_[i_] : '\0';
      if (q != '"' && q != '\'') fail("expected a quoted value");
      const auto end = s_.find(q, i_ + 1);
      if (end == std::string::npos) fail("unterminated attribute value");
      if (node->attrs.count(key)) fail("duplicate attribute " + key);
      node->attrs[key] = decode(s_.substr(i_ + 1, end - i_ - 1));
      i_ = end + 1;
    }
    for (;;) {
      const auto lt = s_.find('<', i_);
      if (lt == std::string::npos) fail("unterminated element " + node->name);
      node->text += decode(s_.substr(i_, lt - i_));
      i_ = lt;
      if (s_.compare(i_, 2, "</") == 0) {
        i_ += 2;
        const std::string closing = parseName();
        if (closing != node->name) fail("</" + closing + "> closes <" + node->name + ">");
        skipSpace();
        if (i_ >= s_.size() || s_[i_] != '>') fail("expected '>'");
        ++i_;
        return node;
      }
      if (s_.compare(i_, 4, "<!--") == 0) {
        skipMisc();
        continue;
      }
      node->children.push_back(parseElement());
    }
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

void collect(const XmlNode& n, const std::string& name, std::vector<const XmlNode*>& out) {
  if (n.name == name) out.push_back(&n);
  for (const auto& c : n.children) collect(*c, name, out);
}
std::vector<const XmlNode*> all(const XmlNode& root, const std::string& name) {
  std::vector<const XmlNode*> out;
  collect(root, name, out);
  return out;
}
const XmlNode* layerGroup(const XmlNode& root, const std::string& layer) {
  for (const XmlNode* g : all(root, "g"))
    if (g->attrs.count("data-layer") && g->attrs.at("data-layer") == layer) return g;
  return nullptr;
}
std::size_t childCount(const XmlNode& n, const std::string& name) {
  std::size_t k = 0;
  for (const auto& c : n.children) k += c->name == name;
  return k;
}
std::vector<double> numbersIn(const std::string& d) {
  std::vector<double> v;
  std::istringstream in(d);
  std::string tok;
  while (in >> tok)
    if (tok != "M" && tok != "L") v.push_back(std::stod(tok));
  return v;
}

// ---- The scene under test -------------------------------------------------------------------

Scene testScene() {
  auto map = CostMap::create(20, 20, 0.5, {0, 0, 0}).value();
  for (int y = 5; y < 9; ++y)
    for (int x = 8; x < 12; ++x) map.setCellCost(x, y, kLethalCost);
  const Palette pal = Palette::paper();
  Panel p;
  p.title = "GEGRH <step 12> & \"more\"";
  p.layers.push_back({"maps", true, ImageLayer{std::make_shared<const CostMap>(std::move(map)), ColorMap::grey(), 1}});
  PolylineLayer exp;
  exp.style = {pal.expansions, 1.0f, std::nullopt};
  for (int i = 0; i < 25; ++i) exp.addSegment({1.0, 1.0 + 0.3 * i}, {2.0, 1.2 + 0.3 * i});
  p.layers.push_back({"expansions", true, exp});
  PolylineLayer sol;
  sol.style = {pal.solution, 3.0f, std::nullopt};
  sol.addPolyline(std::vector<Point2>{{1, 1}, {3, 8}, {8, 9.5}, {9, 2}});
  p.layers.push_back({"solution", true, sol});
  PolylineLayer reroute;
  reroute.style = {pal.secondaryReroute, 2.0f, Dash{5, 3}};
  reroute.addPolyline(std::vector<Point2>{{3, 8}, {5, 3}});
  reroute.addPolyline(std::vector<Point2>{{5, 3}, {9, 2}});
  p.layers.push_back({"reroutes", true, reroute});
  PointLayer sg;
  sg.markers.push_back({{1, 1}, 6, pal.start, MarkerShape::Circle, {0, 0, 0, 255}, 1.5f});
  sg.markers.push_back({{9, 2}, 6, pal.goal, MarkerShape::Diamond});
  sg.markers.push_back({{5, 5}, 5, pal.invalid, MarkerShape::Cross});
  p.layers.push_back({"start_goal", true, sg});
  PolygonLayer fp;
  fp.polygons.push_back({{{1, 1}, {1.8, 1}, {1.8, 1.5}, {1, 1.5}}, Rgba{0, 0, 255, 80}, {0, 0, 255, 255}, 1.0f});
  p.layers.push_back({"footprint", true, fp});
  TextLayer text;
  text.labels.push_back({{9, 2}, "goal <G>", {0, 0, 0, 255}});
  p.layers.push_back({"labels", true, text});
  PolylineLayer hidden;
  hidden.addSegment({0, 0}, {1, 1});
  p.layers.push_back({"hidden_layer", false, hidden});
  Scene s;
  s.panels.push_back(p);
  s.legend.entries = {{pal.solution, "solution", LegendKind::Line}, {pal.expansions, "expansions", LegendKind::Line}};
  return s;
}

TEST(SvgWriter, EscapesText) {
  EXPECT_EQ(escapeXml("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos;&gt;");
  EXPECT_EQ(escapeXml(std::string("x\x01y\tz")), "xy\tz");
}

TEST(SvgWriter, Base64MatchesRfc4648Vectors) {
  auto b64 = [](std::string s) {
    return base64Encode(std::span(reinterpret_cast<const std::uint8_t*>(s.data()), s.size()));
  };
  EXPECT_EQ(b64(""), "");
  EXPECT_EQ(b64("f"), "Zg==");
  EXPECT_EQ(b64("fo"), "Zm8=");
  EXPECT_EQ(b64("foo"), "Zm9v");
  EXPECT_EQ(b64("foobar"), "Zm9vYmFy");
}

TEST(SvgWriter, OutputIsWellFormedWithOneGroupPerLayer) {
  const Scene scene = testScene();
  auto svg = writeSvg(scene, {400, 400, true});
  ASSERT_TRUE(svg.ok()) << svg.error().describe();
  std::unique_ptr<XmlNode> root;
  ASSERT_NO_THROW(root = XmlParser(*svg).parseDocument());
  EXPECT_EQ(root->name, "svg");
  EXPECT_EQ(root->attrs.at("viewBox"), "0 0 400 400");
  EXPECT_EQ(all(*root, "g").size() >= 7u, true);
  EXPECT_EQ(childCount(*layerGroup(*root, "expansions"), "path"), 25u);
  EXPECT_EQ(childCount(*layerGroup(*root, "solution"), "path"), 1u);
  EXPECT_EQ(childCount(*layerGroup(*root, "reroutes"), "path"), 2u);
  EXPECT_EQ(childCount(*layerGroup(*root, "start_goal"), "path"), 3u);
  EXPECT_EQ(childCount(*layerGroup(*root, "footprint"), "path"), 1u);
  EXPECT_EQ(childCount(*layerGroup(*root, "labels"), "text"), 1u);
  EXPECT_EQ(childCount(*layerGroup(*root, "maps"), "image"), 1u);
  EXPECT_EQ(layerGroup(*root, "hidden_layer"), nullptr) << "invisible layers are not written";
  for (const Layer& l : scene.panels[0].layers) {
    if (!l.visible || std::holds_alternative<ImageLayer>(l.content) || std::holds_alternative<TextLayer>(l.content)) continue;
    EXPECT_EQ(childCount(*layerGroup(*root, l.path), "path"), primitiveCount(l)) << l.path;
  }
  EXPECT_EQ(layerGroup(*root, "reroutes")->attrs.at("stroke-dasharray"), "5 3");
  EXPECT_EQ(layerGroup(*root, "solution")->attrs.at("stroke"), "#00aa00");
}

TEST(SvgWriter, TextIsEscapedAndRoundTrips) {
  auto svg = writeSvg(testScene(), {400, 400, false});
  ASSERT_TRUE(svg.ok());
  EXPECT_EQ(svg->find("<step 12>"), std::string::npos);
  const auto root = XmlParser(*svg).parseDocument();
  bool foundTitle = false, foundLabel = false;
  for (const XmlNode* t : all(*root, "text")) {
    foundTitle |= t->text == "GEGRH <step 12> & \"more\"";
    foundLabel |= t->text == "goal <G>";
  }
  EXPECT_TRUE(foundTitle);
  EXPECT_TRUE(foundLabel);
  std::vector<std::string> legendTexts;
  for (const XmlNode* t : all(*root, "text"))
    if (t->attrs.at("class") == "legend-label") legendTexts.push_back(t->text);
  EXPECT_EQ(legendTexts, (std::vector<std::string>{"solution", "expansions"}));
}

TEST(SvgWriter, SolutionCoordinatesAreTheSharedTransform) {
  const Scene scene = testScene();
  const int w = 640, h = 480;
  auto svg = writeSvg(scene, {w, h, true});
  ASSERT_TRUE(svg.ok());
  const auto root = XmlParser(*svg).parseDocument();
  const XmlNode* g = layerGroup(*root, "solution");
  ASSERT_NE(g, nullptr);
  const auto nums = numbersIn(g->children.at(0)->attrs.at("d"));
  const auto layout = layoutPanels(scene, w, h);
  const auto& sol = std::get<PolylineLayer>(scene.panels[0].findLayer("solution")->content);
  const auto pts = sol.polyline(0);
  ASSERT_EQ(nums.size(), 2 * pts.size());
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const auto px = layout[0].transform.toPixel(pts[k]);
    EXPECT_NEAR(nums[2 * k], px[0], 1e-3);
    EXPECT_NEAR(nums[2 * k + 1], px[1], 1e-3);
    EXPECT_TRUE(layout[0].viewport.contains(px[0], px[1]));
  }
}

TEST(SvgWriter, MapImageIsAnEmbeddedPngPlacedOnTheMap) {
  const Scene scene = testScene();
  auto svg = writeSvg(scene, {400, 400, true});
  ASSERT_TRUE(svg.ok());
  const auto root = XmlParser(*svg).parseDocument();
  const XmlNode* img = layerGroup(*root, "maps")->children.at(0).get();
  const std::string href = img->attrs.at("href");
  ASSERT_EQ(href.rfind("data:image/png;base64,iVBORw0KGgo", 0), 0u) << href.substr(0, 40);
  // matrix(a b c d e f) maps image (0, 0) to the map's top-left corner (world (0, 10)).
  double a, b, c, d, e, f;
  ASSERT_EQ(std::sscanf(img->attrs.at("transform").c_str(), "matrix(%lf %lf %lf %lf %lf %lf)", &a, &b, &c, &d, &e, &f), 6);
  const auto layout = layoutPanels(scene, 400, 400);
  const auto tl = layout[0].transform.toPixel(0, 10);
  EXPECT_NEAR(e, tl[0], 1e-3);
  EXPECT_NEAR(f, tl[1], 1e-3);
  EXPECT_NEAR(a * 20, 10 * layout[0].transform.scale, 1e-2);  // 20 image px = 10 m
}

TEST(SvgWriter, ScaleBarHasAWhiteBackingBoxUnderTheBarAndLabel) {
  const Scene scene = testScene();
  auto svg = writeSvg(scene, {400, 400, true});
  ASSERT_TRUE(svg.ok());
  const auto root = XmlParser(*svg).parseDocument();
  const XmlNode* bar = nullptr;
  for (const XmlNode* g : all(*root, "g"))
    if (g->attrs.count("class") && g->attrs.at("class") == "scalebar") bar = g;
  ASSERT_NE(bar, nullptr);
  ASSERT_GE(bar->children.size(), 3u);
  // Box first (underneath), then the bar's path, then the label.
  const XmlNode& box = *bar->children[0];
  EXPECT_EQ(box.name, "rect");
  EXPECT_EQ(box.attrs.at("class"), "scalebar-box");
  EXPECT_EQ(box.attrs.at("fill"), "#ffffff");
  EXPECT_NEAR(std::stod(box.attrs.at("fill-opacity")), kScaleBarBoxColor.a / 255.0, 1e-3);
  EXPECT_EQ(bar->children[1]->name, "path");
  EXPECT_EQ(bar->children.back()->name, "text");
  const ScaleBarLayout sb = scaleBarLayout(layoutPanels(scene, 400, 400)[0], scene.layout.textPx);
  EXPECT_NEAR(std::stod(box.attrs.at("x")), sb.box.x, 1e-3);
  EXPECT_NEAR(std::stod(box.attrs.at("y")), sb.box.y, 1e-3);
  EXPECT_NEAR(std::stod(box.attrs.at("width")), sb.box.width, 1e-3);
  EXPECT_NEAR(std::stod(box.attrs.at("height")), sb.box.height, 1e-3);
}

TEST(SvgWriter, RefusesBadSizes) {
  EXPECT_EQ(writeSvg(testScene(), {0, 100, true}).error().kind, ErrorKind::Invalid);
  EXPECT_EQ(writeSvg(testScene(), {100000, 100, true}).error().kind, ErrorKind::TooLarge);
}

TEST(SvgWriter, WritesAFile) {
  const auto file = std::filesystem::temp_directory_path() / "hyposcope_test_svg_writer.svg";
  ASSERT_TRUE(writeSvgFile(testScene(), {300, 300, true}, file).ok());
  EXPECT_GT(std::filesystem::file_size(file), 1000u);
  std::filesystem::remove(file);
  EXPECT_EQ(writeSvgFile(testScene(), {300, 300, true}, "/nonexistent-dir/x.svg").error().kind, ErrorKind::Io);
}

TEST(SvgWriter, CheckerCatchesMalformedXml) {
  // The checker itself must be able to fail.
  EXPECT_THROW(XmlParser("<svg><g></svg>").parseDocument(), std::runtime_error);
  EXPECT_THROW(XmlParser("<svg a=\"1\" a=\"2\"/>").parseDocument(), std::runtime_error);
  EXPECT_THROW(XmlParser("<svg>a < b</svg>").parseDocument(), std::runtime_error);
  EXPECT_THROW(XmlParser("<svg>&nbsp;</svg>").parseDocument(), std::runtime_error);
  EXPECT_NO_THROW(XmlParser("<?xml version=\"1.0\"?>\n<svg><g x='1'>t &amp; u</g></svg>\n").parseDocument());
}

}  // namespace
}  // namespace hyposcope
