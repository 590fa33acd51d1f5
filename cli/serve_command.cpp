// SPDX-License-Identifier: Apache-2.0
// `msum serve`: the interactive page and the JSON API over HTTP (cpp-httplib), on loopback by default.
#include <httplib.h>
#include <signal.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <mutex>
#include <thread>

#include "commands.hpp"
#include "exit_codes.hpp"
#include "heap_accounting.hpp"
#include "method_options.hpp"
#include "serve_api.hpp"
#include "web_assets.hpp"

namespace msum::cli {

namespace {

struct ServeArgs {
  std::string host = "127.0.0.1";
  int port = 8080;
  std::size_t max_body = std::size_t{16} << 20;
  double request_timeout = 30;
  double max_memory_mb = 0;  ///< > 0: the heap bytes one request may hold, in MB (2^20 bytes)
  int threads = 0;
  bool quiet = false;
};

const WebAsset* find_asset(std::string_view name) {
  for (const WebAsset& a : web_assets())
    if (a.name == name) return &a;
  return nullptr;
}

void reply(httplib::Response& res, const ApiResponse& r) {
  res.status = r.status;
  res.set_content(r.body, "application/json");
}

// GET /api/examples: the names of the bundled examples, served under /assets/examples/.
std::string examples_json() {
  std::string out = "{\"examples\": [";
  bool first = true;
  for (const WebAsset& a : web_assets()) {
    if (a.name.rfind("examples/", 0) != 0) continue;
    out += first ? "\"" : ", \"";
    out += std::string(a.name.substr(9)) + "\"";
    first = false;
  }
  return out + "]}\n";
}

// "a, b, c" as ["a", "b", "c"] (the names are plain words: no quotes to escape).
std::string json_names(const std::string& comma_separated) {
  std::string out = "[";
  std::size_t start = 0;
  while (start < comma_separated.size()) {
    std::size_t end = comma_separated.find(", ", start);
    if (end == std::string::npos) end = comma_separated.size();
    out += (start == 0 ? "\"" : ", \"") + comma_separated.substr(start, end - start) + "\"";
    start = end + 2;
  }
  return out + "]";
}

// GET /api/options: the names the page may choose among (the library's tables, as the CLI's help).
std::string options_json() {
  return "{\"methods\": " + json_names(sum_method_names()) + ", \"decompositions\": " +
         json_names(decomposition_names()) + ", \"unions\": " + json_names(union_method_names()) + "}\n";
}

void add_routes(httplib::Server& server, const ApiLimits& limits) {
  server.Get("/", [](const httplib::Request&, httplib::Response& res) {
    const WebAsset* page = find_asset("index.html");
    if (page == nullptr) {
      reply(res, api_error(404, "this msum was built without its page (web/index.html)"));
      return;
    }
    res.set_content(std::string(page->body), std::string(page->mime).c_str());
  });
  server.Get("/assets/(.+)", [](const httplib::Request& req, httplib::Response& res) {
    const WebAsset* asset = find_asset(req.matches[1].str());
    if (asset == nullptr) {
      reply(res, api_error(404, "no asset " + req.matches[1].str()));
      return;
    }
    res.set_content(std::string(asset->body), std::string(asset->mime).c_str());
  });
  server.Get("/api/examples", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(examples_json(), "application/json");
  });
  server.Get("/api/options", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(options_json(), "application/json");
  });
  server.Post(R"(/api/([a-z]+))", [limits](const httplib::Request& req, httplib::Response& res) {
    reply(res, api_request(req.matches[1].str(), req.body, limits));
  });
  // Statuses httplib sets by itself (404 no route, 413 body too large, 400 bad HTTP) get a JSON body too.
  server.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    std::string message = "HTTP status " + std::to_string(res.status);
    if (res.status == 404) message = "no route " + req.method + " " + req.path;
    if (res.status == 400) message = "not an HTTP request msum serve reads (" + req.method + " " + req.path + ")";
    if (res.status == 413) message = "the request body is larger than --max-body";
    reply(res, api_error(res.status, message));
  });
  server.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "unknown exception";
    try {
      std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = e.what();
    } catch (...) {
    }
    reply(res, api_error(500, "internal error (a bug in msum): " + what));
  });
}

int run_serve(const ServeArgs& args) {
  // SIGINT and SIGTERM stop the server from a thread of their own (the pool's threads inherit the mask).
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  httplib::Server server;
  // httplib's default sets SO_REUSEPORT, with which a second msum serve on the same port binds
  // too and the kernel splits the connections between the two; SO_REUSEADDR alone refuses a port
  // in use (and still allows a restart while old connections are in TIME_WAIT).
  server.set_socket_options([](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
  });
  if (args.threads > 0) server.new_task_queue = [n = args.threads] { return new httplib::ThreadPool(n); };
  server.set_payload_max_length(args.max_body);
  ApiLimits limits;
  limits.request_timeout = std::chrono::nanoseconds(static_cast<std::int64_t>(std::ceil(args.request_timeout * 1e9)));
  if (args.max_memory_mb > 0) {
    limits.max_memory_bytes = static_cast<std::size_t>(std::ceil(args.max_memory_mb * 1024.0 * 1024.0));
    enable_heap_accounting();  // before the pool's threads start
  }
  add_routes(server, limits);
  if (!args.quiet) {
    auto log_mutex = std::make_shared<std::mutex>();
    server.set_logger([log_mutex](const httplib::Request& req, const httplib::Response& res) {
      const std::lock_guard<std::mutex> lock(*log_mutex);
      std::cerr << "msum serve: " << req.method << ' ' << req.path << ' ' << res.status << '\n';
    });
  }
  int port = args.port;
  if (port == 0) {
    port = server.bind_to_any_port(args.host);
  } else if (!server.bind_to_port(args.host, port)) {
    port = -1;
  }
  if (port < 0) return report(kExitUsage, "cannot listen on " + args.host + ":" + std::to_string(args.port));
  const std::string shown = args.host.find(':') != std::string::npos ? "[" + args.host + "]" : args.host;
  std::cout << "msum: serving on http://" << shown << ":" << port << "/ (open it in a browser; Ctrl-C stops)"
            << std::endl;
  if (args.host != "127.0.0.1" && args.host != "localhost" && args.host != "::1")
    std::cerr << "msum: note: listening beyond loopback (" << args.host << "); msum serve has no authentication\n";

  std::thread stopper([&server, stop_signals] {
    int signal_number = 0;
    sigwait(&stop_signals, &signal_number);
    server.stop();
  });
  const bool ok = server.listen_after_bind();
  if (!ok) pthread_kill(stopper.native_handle(), SIGTERM);  // wakes the stopper's sigwait
  stopper.join();
  return ok ? kExitOk : report(kExitUsage, "the server stopped with an error");
}

}  // namespace

Command add_serve_command(CLI::App& app) {
  auto args = std::make_shared<ServeArgs>();
  CLI::App* cmd = app.add_subcommand("serve", kServeDescription);
  cmd->footer(
      "Routes: GET / (the page), GET /assets/NAME, GET /api/examples, /api/options, POST /api/sum, /api/decompose,\n"
      "/api/boolean, /api/cspace, /api/plan, /api/contain, /api/separate, /api/nfp (JSON in, the CLI's --format\n"
      "json out; see docs/cli.md). Ctrl-C or SIGTERM stops.\n"
      "Example: msum serve --port 8080, then open http://127.0.0.1:8080/");
  cmd->add_option("--port", args->port, "TCP port (0: any free port, printed)")->capture_default_str()->check(CLI::Range(0, 65535));
  cmd->add_option("--host", args->host, "Address to listen on (beyond loopback anyone who can reach it may use it)")
      ->capture_default_str();
  cmd->add_option("--max-body", args->max_body, "Largest request body in bytes; larger ones get 413")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--request-timeout", args->request_timeout,
                  "Wall time allowed per API request in SECONDS; past it the request answers 503")
      ->type_name("SECONDS")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--max-memory", args->max_memory_mb,
                  "Heap memory one API request may hold, in MB (2^20 bytes), counted per request; past it the "
                  "request answers 503 (see docs/cli.md)")
      ->type_name("MB")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--threads", args->threads, "Requests served at once (default: httplib's pool size)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--quiet", args->quiet, "No line on stderr per request");
  return {cmd, [args] { return run_serve(*args); }};
}

}  // namespace msum::cli
