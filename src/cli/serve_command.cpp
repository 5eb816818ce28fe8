// `glint serve SCENE`: the live preview. Prints the URL, serves until SIGINT or SIGTERM, then
// stops the server (removing its temp folder) and exits 130 / 143.
#include <pthread.h>
#include <signal.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include "cli/commands.h"
#include "cli/job_printing.h"
#include "glint/serve/server.h"

namespace glint::cli {

int run_serve(const ServeArgs& args) {
  if (args.bind != "127.0.0.1") {
    std::fprintf(stderr,
                 "glint: warning: --bind %s: the preview is reachable from other machines; it "
                 "has no authentication\n",
                 args.bind.c_str());
  }
  // Blocked here, before any thread starts, so every thread inherits the mask and this one
  // receives them with sigwait (main's handler would exit without stopping the server).
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  serve::PreviewOptions options;
  options.scene_path = args.scene;
  options.color = {args.ocio, env_ocio(), args.display, args.view, ""};
  options.threads = args.threads;
  serve::Preview preview(options);
  preview.render();
  serve::Server server(preview, {args.bind, args.port});
  const int port = server.start();
  if (port == 0) {
    std::fprintf(stderr, "glint: error: cannot listen on %s:%d\n", args.bind.c_str(), args.port);
    return kExitRuntime;
  }
  const std::string url = "http://" + args.bind + ":" + std::to_string(port) + "/";
  std::printf("glint serve: %s on %s (Ctrl-C stops)\n", args.scene.c_str(), url.c_str());
  std::fflush(stdout);
  const serve::Frame first = preview.frame();
  if (!first.diagnostics.empty()) std::fputs(first.diagnostics.c_str(), stderr);
  if (args.open) {
    const std::string command = "xdg-open '" + url + "' >/dev/null 2>&1 &";
    if (std::system(command.c_str()) != 0) {
      std::fprintf(stderr, "glint: warning: --open: cannot start a browser; open %s\n",
                   url.c_str());
    }
  }
  int sig = 0;
  sigwait(&signals, &sig);
  server.stop();
  return 128 + sig;
}

}  // namespace glint::cli
