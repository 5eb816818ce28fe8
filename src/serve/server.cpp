// The HTTP side: cpp-httplib routes over a Preview, the Host check before every route, the
// SSE stream and the file watcher thread.
#include <httplib.h>

#include <atomic>
#include <cstdlib>
#include <thread>

#include <nlohmann/json.hpp>

#include "glint/batch/json_text.h"
#include "glint/serve/server.h"

namespace glint::serve {

namespace {

// How long an SSE connection waits for a frame before it sends a keep-alive comment (and
// notices that the server stops).
constexpr std::chrono::milliseconds kEventWait{1000};

std::string frame_json(const Frame& f) {
  nlohmann::ordered_json j;
  j["serial"] = f.serial;
  j["image_serial"] = f.image_serial;
  j["ok"] = f.ok;
  j["mode"] = f.mode;
  j["why"] = f.why;
  j["milliseconds"] = f.milliseconds;
  j["times"] = {{"load", f.times.load},
                {"shade", f.times.shade},
                {"colour", f.times.colour},
                {"write", f.times.write}};
  j["diagnostics"] = f.diagnostics;
  return batch::json_text(j);
}

}  // namespace

struct Server::Impl {
  Preview& preview;
  ServerOptions options;
  httplib::Server http;
  std::thread listener, watcher;
  std::atomic<bool> stopping{false};
  int port = 0;

  Impl(Preview& p, ServerOptions o) : preview(p), options(std::move(o)) {}

  void routes() {
    http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      if (host_allowed(req.get_header_value("Host"), options.bind, port)) {
        return httplib::Server::HandlerResponse::Unhandled;
      }
      res.status = 403;
      res.set_content("glint serve: refused: the Host header must be " + options.bind + ":" +
                          std::to_string(port) + "\n",
                      "text/plain");
      return httplib::Server::HandlerResponse::Handled;
    });
    http.Get("/", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(page_html(), "text/html; charset=utf-8");
    });
    http.Get("/image.png", [this](const httplib::Request&, httplib::Response& res) {
      const Frame f = preview.frame();
      if (f.png.empty()) {
        res.status = 404;
        res.set_content("no image yet\n", "text/plain");
        return;
      }
      res.set_header("Cache-Control", "no-store");
      res.set_content(f.png, "image/png");
    });
    http.Get("/frame", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(frame_json(preview.frame()), "application/json");
    });
    http.Get("/diagnostics", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(preview.frame().diagnostics, "text/plain; charset=utf-8");
    });
    http.Get("/params", [this](const httplib::Request&, httplib::Response& res) {
      const Frame f = preview.frame();
      res.set_content(params_json(f.params, f.choices), "application/json");
    });
    http.Get("/views", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(preview.views_json(), "application/json");
    });
    http.Get("/pick", [this](const httplib::Request& req, httplib::Response& res) {
      std::string error;
      const std::string json = preview.pick(std::atoi(req.get_param_value("x").c_str()),
                                            std::atoi(req.get_param_value("y").c_str()),
                                            req.get_param_value("light"), error);
      res.status = error.empty() ? 200 : 400;
      res.set_content(error.empty() ? json : error,
                      error.empty() ? "application/json" : "text/plain; charset=utf-8");
    });
    http.Get("/set-arguments", [this](const httplib::Request&, httplib::Response& res) {
      res.set_content(preview.set_arguments(), "text/plain; charset=utf-8");
    });
    http.Post("/set", [this](const httplib::Request& req, httplib::Response& res) {
      const std::string error =
          preview.set_param(req.get_param_value("name"), req.get_param_value("value"));
      res.status = error.empty() ? 200 : 400;
      res.set_content(error.empty() ? frame_json(preview.frame()) : error,
                      error.empty() ? "application/json" : "text/plain; charset=utf-8");
    });
    http.Post("/view", [this](const httplib::Request& req, httplib::Response& res) {
      const std::string error =
          preview.set_view(req.get_param_value("display"), req.get_param_value("view"));
      res.status = error.empty() ? 200 : 400;
      res.set_content(error.empty() ? frame_json(preview.frame()) : error,
                      error.empty() ? "application/json" : "text/plain; charset=utf-8");
    });
    http.Get("/events", [this](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-store");
      auto last = std::make_shared<uint64_t>(0);
      res.set_chunked_content_provider(
          "text/event-stream", [this, last](size_t, httplib::DataSink& sink) {
            if (stopping) return false;
            const uint64_t serial = preview.wait_frame(*last, kEventWait);
            std::string msg;
            if (serial > *last) {
              const Frame f = preview.frame();
              *last = f.serial;
              msg = sse_message("frame", frame_json(f));
            } else {
              msg = ": keep-alive\n\n";
            }
            return sink.write(msg.data(), msg.size());
          });
    });
  }
};

Server::Server(Preview& preview, ServerOptions options)
    : impl_(std::make_unique<Impl>(preview, std::move(options))) {}

Server::~Server() {
  stop();
}

int Server::start() {
  Impl& m = *impl_;
  m.port = m.options.port == 0
               ? m.http.bind_to_any_port(m.options.bind)
               : (m.http.bind_to_port(m.options.bind, m.options.port) ? m.options.port : -1);
  if (m.port <= 0) return 0;
  m.routes();
  m.listener = std::thread([&m] { m.http.listen_after_bind(); });
  m.watcher = std::thread([&m] {
    while (!m.stopping) {
      std::this_thread::sleep_for(kPollInterval);
      if (!m.stopping) m.preview.poll_files();
    }
  });
  return m.port;
}

void Server::stop() {
  Impl& m = *impl_;
  m.stopping = true;
  m.http.stop();
  if (m.listener.joinable()) m.listener.join();
  if (m.watcher.joinable()) m.watcher.join();
}

void Server::wait() {
  if (impl_->listener.joinable()) impl_->listener.join();
}

}  // namespace glint::serve
