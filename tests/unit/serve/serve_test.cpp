// glint serve without a browser: the Host check, SSE framing, the parameter list, and the
// HTTP endpoints of a real server on a free port (cpp-httplib's client), compared with what
// the glint CLI prints and renders.
#include <gtest/gtest.h>
#include <httplib.h>
#include <stdlib.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "glint/io/image_reader.h"
#include "glint/serve/server.h"

namespace glint::serve {
namespace {

namespace fs = std::filesystem;

TEST(Host, OnlyTheBoundAddressAndPort) {
  EXPECT_TRUE(host_allowed("127.0.0.1:8080", "127.0.0.1", 8080));
  EXPECT_TRUE(host_allowed("localhost:8080", "127.0.0.1", 8080));
  EXPECT_FALSE(host_allowed("127.0.0.1:8081", "127.0.0.1", 8080));
  EXPECT_FALSE(host_allowed("127.0.0.1", "127.0.0.1", 8080));
  EXPECT_FALSE(host_allowed("evil.example:8080", "127.0.0.1", 8080));
  EXPECT_FALSE(host_allowed("", "127.0.0.1", 8080));
  EXPECT_TRUE(host_allowed("10.0.0.5:9000", "10.0.0.5", 9000));
  EXPECT_FALSE(host_allowed("localhost:9000", "10.0.0.5", 9000));
}

TEST(Sse, OneDataLinePerLineAndABlankLine) {
  EXPECT_EQ(sse_message("frame", "{\"a\":1}"), "event: frame\ndata: {\"a\":1}\n\n");
  EXPECT_EQ(sse_message("x", "one\ntwo"), "event: x\ndata: one\ndata: two\n\n");
  EXPECT_EQ(sse_message("x", ""), "event: x\ndata: \n\n");
}

TEST(Params, KindsAndDefaultRanges) {
  EXPECT_EQ(
      params_json({{"shininess", "32"},
                   {"tint", "[0.2 0.4 0.9]"},
                   {"mode", "phong"},
                   {"z", "0"},
                   {"n", "-0.5"}}),
      R"([{"name":"mode","value":"phong","kind":"text"},)"
      R"({"name":"n","value":"-0.5","kind":"number","min":-2.0,"max":0.0,"step":0.002},)"
      R"({"name":"shininess","value":"32","kind":"number","min":0.0,"max":128.0,"step":0.128},)"
      R"({"name":"tint","value":"[0.2 0.4 0.9]","kind":"vector"},)"
      R"({"name":"z","value":"0","kind":"number","min":-1.0,"max":1.0,"step":0.002}])");
}

TEST(Page, IsOneSelfContainedDocument) {
  const std::string& page = page_html();
  EXPECT_EQ(page.rfind("<!doctype html>", 0), 0u);
  EXPECT_NE(page.find("new EventSource(\"/events\")"), std::string::npos);
  EXPECT_EQ(page.find("src=\"http"), std::string::npos);  // nothing from elsewhere
}

// A scene in a temp folder with an include, and the CLI's output for the same requests.
class ServeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = (fs::temp_directory_path() / "glint-serve-test-XXXXXX").string();
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir_ = pattern;
    write("mat.glint",
          "glint 1\nmaterial red { ambient [0.1 0 0]  diffuse [0.8 0.1 0.1]  specular [1 1 1]  "
          "shininess $shininess }\n");
    write("scene.glint", kScene);
    preview_ = std::make_unique<Preview>(PreviewOptions{scene(), {}, 1});
    preview_->render();
    server_ = std::make_unique<Server>(*preview_, ServerOptions{"127.0.0.1", 0});
    port_ = server_->start();
    ASSERT_GT(port_, 0);
    client_ = std::make_unique<httplib::Client>("127.0.0.1", port_);
  }
  void TearDown() override {
    client_.reset();
    server_.reset();
    preview_.reset();
    fs::remove_all(dir_);
  }

  static constexpr const char* kScene =
      "glint 1\n"
      "image { size 64 48 }\n"
      "camera { position [0 0 4]  look_at [0 0 0]  fov 40deg }\n"
      "param shininess = 32\n"
      "include \"mat.glint\"\n"
      "light key point { position [2 2 3] }\n"
      "object ball { icosphere 3  material red  shading phong }\n";

  std::string scene() const { return dir_ + "/scene.glint"; }
  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ + "/" + name) << text;
  }
  // Runs the glint CLI; its stdout and stderr together.
  std::string glint(const std::string& args) {
    const std::string command = std::string(GLINT_EXE) + " " + args + " 2>&1";
    std::string out;
    FILE* p = ::popen(command.c_str(), "r");
    std::array<char, 4096> buf;
    while (size_t n = std::fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
    ::pclose(p);
    return out;
  }
  // The pixels of PNG bytes (through a file: io reads files).
  FloatImage decode(const std::string& png) {
    const std::string path = dir_ + "/got.png";
    std::ofstream(path, std::ios::binary) << png;
    return io::read_image(path);
  }
  void expect_same_pixels(const std::string& png, const std::string& cli_path) {
    const FloatImage got = decode(png), want = io::read_image(cli_path);
    ASSERT_EQ(got.width, want.width);
    ASSERT_EQ(got.height, want.height);
    ASSERT_EQ(got.channel_names, want.channel_names);
    EXPECT_TRUE(std::equal(got.pixels.begin(), got.pixels.end(), want.pixels.begin()));
  }

  std::string dir_;
  std::unique_ptr<Preview> preview_;
  std::unique_ptr<Server> server_;
  std::unique_ptr<httplib::Client> client_;
  int port_ = 0;
};

TEST_F(ServeTest, RefusesAForeignHost) {
  const auto ok = client_->Get("/");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
  EXPECT_EQ(ok->body, page_html());
  const auto bad = client_->Get("/image.png", {{"Host", "evil.example:" + std::to_string(port_)}});
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 403);
  EXPECT_EQ(bad->body, "glint serve: refused: the Host header must be 127.0.0.1:" +
                           std::to_string(port_) + "\n");
}

TEST_F(ServeTest, NoFilesFromDisk) {
  for (const char* path : {"/scene.glint", "/../scene.glint", "/etc/passwd", "/mat.glint"}) {
    const auto r = client_->Get(path);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 404) << path;
  }
}

TEST_F(ServeTest, ImageEqualsTheCliRender) {
  const auto r = client_->Get("/image.png");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->get_header_value("Content-Type"), "image/png");
  glint("render " + scene() + " -q -o " + dir_ + "/cli.png");
  expect_same_pixels(r->body, dir_ + "/cli.png");
}

TEST_F(ServeTest, ParamsAndASetValidatedLikeTheCli) {
  auto r = client_->Get("/params");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->body, R"([{"name":"shininess","value":"32","kind":"number","min":0.0,"max":128.0,)"
                     R"("step":0.128}])");

  r = client_->Post("/set", "name=shininess&value=8", "application/x-www-form-urlencoded");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(preview_->frame().params.at("shininess"), "8");
  EXPECT_EQ(client_->Get("/set-arguments")->body, "--set shininess=8");
  glint("render " + scene() + " -q --set shininess=8 -o " + dir_ + "/cli8.png");
  expect_same_pixels(client_->Get("/image.png")->body, dir_ + "/cli8.png");

  // A bad value: the diagnostics `glint check --set` prints, and the previous value stays.
  r = client_->Post("/set", "name=shininess&value=shiny", "application/x-www-form-urlencoded");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(r->body, glint("check -q " + scene() + " --set shininess=shiny"));
  EXPECT_NE(r->body, "");
  r = client_->Post("/set", "name=shinyness&value=3", "application/x-www-form-urlencoded");
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(r->body, glint("check -q " + scene() + " --set shinyness=3"));
  EXPECT_EQ(client_->Get("/set-arguments")->body, "--set shininess=8");
}

TEST_F(ServeTest, AnErrorKeepsTheLastImageAndShowsTheCliDiagnostics) {
  const Frame good = preview_->frame();
  ASSERT_TRUE(good.ok);
  EXPECT_EQ(good.diagnostics, "");
  EXPECT_FALSE(preview_->poll_files());  // nothing changed

  // An error in the include: it is watched too.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a new mtime
  write("mat.glint", "glint 1\nmaterial red { diffuse [0.8 0.1] }\n");
  EXPECT_TRUE(preview_->poll_files());
  const Frame bad = preview_->frame();
  EXPECT_FALSE(bad.ok);
  EXPECT_EQ(bad.image_serial, good.image_serial);
  EXPECT_EQ(bad.png, good.png);
  EXPECT_EQ(bad.diagnostics, glint("check -q " + scene()));
  EXPECT_NE(bad.diagnostics.find("mat.glint:2:"), std::string::npos);
  EXPECT_EQ(client_->Get("/diagnostics")->body, bad.diagnostics);

  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  write("mat.glint",
        "glint 1\nmaterial red { ambient [0.1 0 0]  diffuse [0.8 0.1 0.1]  specular [1 1 1]  "
        "shininess $shininess }\n");
  EXPECT_TRUE(preview_->poll_files());
  const Frame fixed = preview_->frame();
  EXPECT_TRUE(fixed.ok);
  EXPECT_EQ(fixed.diagnostics, "");
  EXPECT_GT(fixed.image_serial, good.image_serial);
  EXPECT_EQ(fixed.png.empty(), false);
}

TEST_F(ServeTest, PickReadsTheCliDebugLayersAtThePixel) {
  const auto r = client_->Get("/pick?x=30&y=20&light=key");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const nlohmann::json j = nlohmann::json::parse(r->body);
  // Full float values: what a 32-bit EXR of the debug layers holds.
  glint("render " + scene() + " -q --debug-light key --bit-depth 32 -o " + dir_ + "/cli.exr");
  const FloatImage want = io::read_image(dir_ + "/cli.exr");
  const float* px = want.pixel(30, 20);
  ASSERT_EQ(j["values"].size(), size_t(want.channels()));
  for (int c = 0; c < want.channels(); ++c) {
    EXPECT_EQ(j["values"][want.channel_names[c]].get<float>(), px[c]) << want.channel_names[c];
  }
  EXPECT_TRUE(j["values"].contains("diffuse.R"));
  EXPECT_GT(j["values"]["diffuse.R"].get<float>(), 0.0f);  // the ball is at the centre

  const auto outside = client_->Get("/pick?x=64&y=0");
  EXPECT_EQ(outside->status, 400);
  EXPECT_EQ(outside->body, "pixel 64 0 is outside the 64x48 image\n");
  const auto unknown = client_->Get("/pick?x=1&y=1&light=kee");
  EXPECT_EQ(unknown->status, 400);
  EXPECT_EQ(unknown->body,
            glint("render " + scene() + " -q --debug-light kee -o " + dir_ + "/x.exr"));
}

TEST_F(ServeTest, PickNamesTheObjectAndMaterialAtThePixel) {
  auto r = client_->Get("/pick?x=32&y=24");
  ASSERT_EQ(r->status, 200) << r->body;
  nlohmann::json j = nlohmann::json::parse(r->body);
  EXPECT_EQ(j["object"], "ball");
  EXPECT_EQ(j["material"], "red");
  EXPECT_EQ(j["face"], "front");
  EXPECT_EQ(j["image"], preview_->frame().image_serial);
  r = client_->Get("/pick?x=0&y=0");
  ASSERT_EQ(r->status, 200) << r->body;
  j = nlohmann::json::parse(r->body);
  EXPECT_TRUE(j["object"].is_null());
  EXPECT_TRUE(j["material"].is_null());
  EXPECT_EQ(j["values"]["R"].get<float>(), 0.0f);  // the default background
}

TEST_F(ServeTest, ASliderMoveReshadesAndAGeometryChangeRenders) {
  const Frame first = preview_->frame();
  EXPECT_EQ(first.mode, "render");
  EXPECT_EQ(first.why, "the first frame");
  ASSERT_EQ(preview_->set_param("shininess", "64"), "");
  const Frame moved = preview_->frame();
  EXPECT_EQ(moved.mode, "reshade");
  EXPECT_EQ(moved.why, "only shading changed");
  glint("render " + scene() + " -q --set shininess=64 -o " + dir_ + "/cli64.png");
  expect_same_pixels(moved.png, dir_ + "/cli64.png");

  // A saved file that moves the ball renders again, with the overrides kept.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a new mtime
  std::string text = kScene;
  text.replace(text.find("shading phong"), 13, "shading phong  translate [0.5 0 0]");
  write("scene.glint", text);
  EXPECT_TRUE(preview_->poll_files());
  const Frame saved = preview_->frame();
  EXPECT_EQ(saved.mode, "render");
  EXPECT_EQ(saved.why, "the geometry of object \"ball\" changed");
  glint("render " + scene() + " -q --set shininess=64 -o " + dir_ + "/cli_saved.png");
  expect_same_pixels(saved.png, dir_ + "/cli_saved.png");
}

TEST_F(ServeTest, AShadingParamIsAMenuOfTheModels) {
  write(
      "menu.glint",
      "glint 1\nimage { size 32 24 }\nparam model = phong\nparam k = 8\n"
      "light key point { position [2 2 3] }\n"
      "object ball { icosphere 2  shading $model  material { shininess $k  specular [1 1 1] } }\n");
  Preview preview(PreviewOptions{dir_ + "/menu.glint", {}, 1});
  preview.render();
  const Frame f = preview.frame();
  ASSERT_TRUE(f.ok) << f.diagnostics;
  EXPECT_EQ(params_json(f.params, f.choices),
            R"([{"name":"k","value":"8","kind":"number","min":0.0,"max":32.0,"step":0.032},)"
            R"({"name":"model","value":"phong","kind":"choice","choices":["flat",)"
            R"("flat_provoking","gouraud","phong","blinn_phong","gooch","cel"]}])");
  ASSERT_EQ(preview.set_param("model", "cel"), "");
  EXPECT_EQ(preview.frame().mode, "reshade");
  glint("render " + dir_ + "/menu.glint -q --set model=cel -o " + dir_ + "/cel.png");
  expect_same_pixels(preview.frame().png, dir_ + "/cel.png");
}

TEST_F(ServeTest, EventStreamSendsTheFrame) {
  std::string received;
  client_->Get("/events", [&](const char* data, size_t n) {
    received.append(data, n);
    return received.find("\n\n") == std::string::npos;  // stop after the first event
  });
  const Frame f = preview_->frame();
  const std::string ms = nlohmann::json(f.milliseconds).dump();
  const std::string times = nlohmann::ordered_json({{"load", f.times.load},
                                                    {"shade", f.times.shade},
                                                    {"colour", f.times.colour},
                                                    {"write", f.times.write}})
                                .dump();
  EXPECT_EQ(received.substr(0, received.find("\n\n") + 2),
            "event: frame\ndata: {\"serial\":1,\"image_serial\":1,\"ok\":true,\"mode\":"
            "\"render\",\"why\":\"the first frame\",\"milliseconds\":" +
                ms + ",\"times\":" + times + ",\"diagnostics\":\"\"}\n\n");
}

}  // namespace
}  // namespace glint::serve
