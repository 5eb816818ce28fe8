// `glint serve`: a live preview of one scene over local HTTP. Each frame goes through the same
// steps as `glint render` (scene::load_scene with the overrides, batch::plan_outputs, the OCIO
// processor, io::write_image of a PNG into a private temp folder), rendered or re-shaded from
// the last visibility (serve/reshader.h), whenever a file the scene reads changes (polled) or
// a parameter or the view is set from the page; "frame" events go to the page as Server-Sent
// Events. Prints nothing.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "glint/batch/job.h"
#include "glint/scene/build.h"

namespace glint::serve {

// How often the watcher compares the mtimes of the scene's files (a documented poll: works on
// every file system, and a save is seen within this long).
inline constexpr std::chrono::milliseconds kPollInterval{200};
// Longest parameter value accepted from the page: far above any number or vector literal.
inline constexpr size_t kMaxParamValueLength = 256;

// True when a request's Host header names the bound address and port exactly ("127.0.0.1:8080";
// "localhost:PORT" too when bound to 127.0.0.1). Anything else is refused (DNS rebinding).
bool host_allowed(const std::string& host_header, const std::string& bind, int port);

// One Server-Sent Event: "event: NAME\n", one "data: LINE\n" per line of `data`, then "\n".
std::string sse_message(const std::string& event, const std::string& data);

// The parameters as a JSON array [{"name", "value", "kind": "choice"|"number"|"vector"|"text",
// "choices", "min", "max", "step"} ...] in name order; "choices" (the words of the menu) for
// a parameter whose `choices` entry holds its value (serve/param_choices.h); min/max/step
// only for numbers: the default range of SPEC "Live preview" (0 to 4 x |value|, or -1 to 1
// for 0; negative values mirrored).
std::string params_json(const std::map<std::string, std::string>& params,
                        const std::map<std::string, std::vector<std::string>>& choices = {});

// The page: one HTML string with its script, served at "/".
const std::string& page_html();

// Server-side milliseconds of one frame, by step.
struct FrameTimes {
  double load = 0;    // read, parse and build the scene with the overrides
  double shade = 0;   // render or re-shade
  double colour = 0;  // plan the output and apply the OCIO processor
  double write = 0;   // encode the PNG and read its bytes back
};

// What the page shows, as of the last render attempt.
struct Frame {
  uint64_t serial = 0;        // increments on every attempt
  uint64_t image_serial = 0;  // the attempt that produced `png` (the last good image)
  std::string png;            // bytes of the last good image; empty before the first
  std::string diagnostics;    // format_diagnostics of the last attempt (empty: clean)
  bool ok = false;            // the last attempt rendered
  // How the last good image was made: "render" (in full) or "reshade" (from the previous
  // visibility), and why (serve/reshader.h: "only shading changed", "the first frame", "the
  // camera changed", ...).
  std::string mode;
  std::string why;
  double milliseconds = 0;  // the last attempt's load + shade + colour + write time
  FrameTimes times;         // the same by step
  std::map<std::string, std::string> params;  // resolved, from the last good load
  // The menus of identifier parameters (serve/param_choices.h), from the last good load.
  std::map<std::string, std::vector<std::string>> choices;
  std::vector<std::string> inputs;  // the files the watcher polls
};

struct PreviewOptions {
  std::string scene_path;
  batch::ColorSettings color;  // as `glint render` gets from its flags
  int threads = 0;
};

// The scene's state and the renders. Thread-safe: the HTTP handlers, the watcher and the
// renders share it.
class Preview {
 public:
  explicit Preview(PreviewOptions options);
  ~Preview();
  Preview(const Preview&) = delete;
  Preview& operator=(const Preview&) = delete;

  // Renders now with the current overrides and display/view.
  void render();
  // Validates NAME=VALUE exactly like --set (a load of the scene with every override); on
  // success keeps it and re-renders; on failure returns the diagnostics as printed, and keeps
  // the previous overrides.
  std::string set_param(const std::string& name, const std::string& value);
  // Selects the OCIO display/view of the PNG and re-renders; the error text, or empty.
  std::string set_view(const std::string& display, const std::string& view);
  // Re-renders when a watched file's mtime changed since the last render; true if it did.
  bool poll_files();

  // The pixel (x, y) (from the top-left) of the last good image, as JSON {"x", "y", "image",
  // "light", "object", "material", "face", "values": {"R": v, "ambient.R": v, ...}}: the
  // image's serial (Frame::image_serial); the object and material the pixel shows (null on
  // the background; "face" "front" or "back"); every channel that `glint render
  // --debug-layers --bit-depth 32` (with --debug-light LIGHT when not empty) writes to an
  // EXR: scene-linear floats before the display transform. Re-shaded from the frame's
  // visibility on the first pick of a frame and light, then kept. An error (no image, a
  // pixel outside, an unknown light) is returned as `error` text, as the CLI prints it.
  std::string pick(int x, int y, const std::string& light, std::string& error);

  Frame frame() const;
  // Waits until a frame newer than `serial` exists or `timeout` passes; the latest serial.
  uint64_t wait_frame(uint64_t serial, std::chrono::milliseconds timeout) const;
  // The overrides as `--set NAME=VALUE ...` arguments.
  std::string set_arguments() const;
  // The OCIO config's displays and each display's views, as JSON {"display": [views]...},
  // with "current": [display, view].
  std::string views_json() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct ServerOptions {
  std::string bind = "127.0.0.1";
  int port = 0;  // 0: a free port
};

// The HTTP server over a Preview. start() binds and serves on a thread of its own and
// returns the bound port (0 on failure); stop() ends it and the watcher.
class Server {
 public:
  Server(Preview& preview, ServerOptions options);
  ~Server();
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;
  int start();
  void stop();
  // Blocks until stop() (from another thread or a signal handler's flag).
  void wait();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace glint::serve
