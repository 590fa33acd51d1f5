// SPDX-License-Identifier: Apache-2.0
// `msum batch [JOBS]`: JSON lines in, one job per line (any API operation), one result line per
// job out, in input order, the jobs run on every core; a bad job gets an error line and the rest go on.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <condition_variable>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include "api_request.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "heap_accounting.hpp"
#include "output.hpp"

namespace msum::cli {

namespace {

using api::json;
using ordered = nlohmann::ordered_json;  // keeps the verbs' key order

struct BatchArgs {
  std::string jobs = "-", output;
  unsigned threads = 0;
  double job_timeout = 0;     ///< > 0: seconds per job
  double job_memory_mb = 0;   ///< > 0: heap MB per job
  bool summary = false;
  CLI::Option* summary_option = nullptr;
};

struct Job {
  std::size_t line = 0;  ///< 1-based line of the jobs file
  std::string text;
};

struct Outcome {
  std::string line;  ///< the result line, '\n' included
  int exit_code = kExitOk;
};

// The job's inputs given as {"path": P} read from the file system, as {"name": P, "text": ...}.
// A file that cannot be read is an ErrorCode::Io error naming it.
std::optional<Error> read_paths(json& job) {
  auto inputs = job.find("inputs");
  if (inputs == job.end() || !inputs->is_array()) return std::nullopt;  // the operation says what it needs
  for (json& input : *inputs) {
    if (!input.is_object()) continue;
    auto path = input.find("path");
    if (path == input.end()) continue;
    if (!path->is_string() || input.contains("text")) throw api::BadRequest{"an input is {\"name\", \"text\"} or {\"path\"}"};
    const std::string file = path->get<std::string>();
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    if (in) text << in.rdbuf();
    if (!in || in.bad()) {
      Error e;
      e.code = ErrorCode::Io;
      e.file = file;
      e.message = "cannot read the file";
      return e;
    }
    if (!input.contains("name")) input["name"] = file;
    input.erase("path");
    input["text"] = text.str();
  }
  return std::nullopt;
}

// One job: {"op": NAME, "inputs": [...], "options": {...}, "id": anything} -> its result line.
Outcome run_job(const Job& job, const ApiLimits& limits) {
  json id;
  ApiResponse response;
  json request = json::parse(job.text, nullptr, false);
  if (request.is_discarded() || !request.is_object()) {
    response = api_error(400, "the job is not a JSON object");
  } else {
    if (auto it = request.find("id"); it != request.end()) id = *it;
    const json op = request.value("op", json());
    const auto& table = api::operations();
    const auto found = std::find_if(table.begin(), table.end(),
                                    [&](const api::Operation& o) { return op.is_string() && o.name == op.get<std::string>(); });
    if (found == table.end()) {
      std::string names;
      for (const api::Operation& o : table) names += (names.empty() ? "" : ", ") + std::string(o.name);
      response = api_error(400, "\"op\" must be one of " + names);
    } else {
      request.erase("op");
      request.erase("id");
      try {
        if (std::optional<Error> e = read_paths(request)) {
          response = api::error_response(*e);
        } else {
          response = api::run_request(request.dump(), limits, found->handle);
        }
      } catch (const api::BadRequest& e) {
        response = api_error(400, e.message);
      }
    }
  }
  ordered line = ordered::object();
  line["line"] = job.line;
  if (!id.is_null()) line["id"] = ordered::parse(id.dump());
  Outcome outcome;
  ordered body = ordered::parse(response.body, nullptr, false);
  if (response.status == 200) {
    line["ok"] = true;
    line["result"] = std::move(body);
  } else {
    line["ok"] = false;
    line["status"] = response.status;
    if (body.is_object()) line.update(body);
    if (!line.contains("exit_code")) line["exit_code"] = kExitUsage;  // a malformed job: a usage error
    outcome.exit_code = line["exit_code"].get<int>();
  }
  outcome.line = line.dump() + "\n";
  return outcome;
}

Result<std::vector<Job>> read_jobs(const std::string& path) {
  std::ifstream file;
  if (path != "-") {
    file.open(path, std::ios::binary);
    if (!file) {
      Error e;
      e.code = ErrorCode::Io;
      e.file = path;
      e.message = "cannot open the jobs file";
      return e;
    }
  }
  std::istream& in = path == "-" ? std::cin : file;
  std::vector<Job> jobs;
  std::string text;
  for (std::size_t line = 1; std::getline(in, text); ++line) {
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;  // blank lines are not jobs
    jobs.push_back({line, std::move(text)});
  }
  if (in.bad()) {
    Error e;
    e.code = ErrorCode::Io;
    e.file = path == "-" ? "<stdin>" : path;
    e.message = "cannot read the jobs";
    return e;
  }
  return jobs;
}

int run_batch(const BatchArgs& args) {
  auto jobs = read_jobs(args.jobs);
  if (!jobs) return report(jobs.error());
  ApiLimits limits;
  limits.request_timeout.reset();
  if (args.job_timeout > 0)
    limits.request_timeout = std::chrono::nanoseconds(static_cast<std::int64_t>(std::ceil(args.job_timeout * 1e9)));
  if (args.job_memory_mb > 0) {
    limits.max_memory_bytes = static_cast<std::size_t>(std::ceil(args.job_memory_mb * 1024.0 * 1024.0));
    enable_heap_accounting();  // before the workers start
  }
  std::ofstream file;
  if (!args.output.empty()) {
    file.open(args.output, std::ios::binary | std::ios::trunc);
    if (!file) return report(kExitUsage, "cannot write " + args.output);
  }
  std::ostream& out = args.output.empty() ? std::cout : file;

  const std::vector<Job>& all = jobs.value();
  std::vector<std::optional<Outcome>> outcomes(all.size());
  std::mutex mutex;
  std::condition_variable ready;
  std::atomic<std::size_t> next{0};
  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers = std::min<std::size_t>(args.threads == 0 ? hardware : args.threads, std::max<std::size_t>(all.size(), 1));
  std::vector<std::thread> pool;
  for (std::size_t w = 0; w < workers; ++w) {
    pool.emplace_back([&] {
      for (std::size_t i; (i = next.fetch_add(1)) < all.size();) {
        Outcome outcome = run_job(all[i], limits);
        const std::lock_guard<std::mutex> lock(mutex);
        outcomes[i] = std::move(outcome);
        ready.notify_all();
      }
    });
  }
  // Results are written in input order as soon as each one and all before it are done.
  std::size_t failed = 0;
  int first_failure = kExitOk;
  for (std::size_t i = 0; i < all.size(); ++i) {
    std::unique_lock<std::mutex> lock(mutex);
    ready.wait(lock, [&] { return outcomes[i].has_value(); });
    const Outcome outcome = std::move(*outcomes[i]);
    outcomes[i].reset();
    lock.unlock();
    out << outcome.line << std::flush;
    if (outcome.exit_code != kExitOk) {
      ++failed;
      if (first_failure == kExitOk) first_failure = outcome.exit_code;
    }
  }
  for (std::thread& t : pool) t.join();
  if (!out) return report(kExitUsage, "cannot write " + (args.output.empty() ? std::string("stdout") : args.output));
  const bool summary = args.summary_option->count() > 0 ? args.summary : !args.output.empty();
  if (summary) {
    std::cerr << "msum batch " << args.jobs << ": " << all.size() << (all.size() == 1 ? " job, " : " jobs, ") << failed
              << " failed; " << workers << (workers == 1 ? " thread\n" : " threads\n");
  }
  return first_failure;
}

}  // namespace

Command add_batch_command(CLI::App& app) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* cmd = app.add_subcommand("batch", "Run JSON-lines jobs (any API operation) on every core, results in input order");
  cmd->footer(
      "One job per line: {\"op\": \"sum\" | \"decompose\" | \"boolean\" | \"cspace\" | \"plan\" | \"contain\" | \"separate\" |\n"
      "\"nfp\", \"inputs\": [{\"name\": \"a.wkt\", \"text\": \"...\"} or {\"path\": \"a.dat\"}, ...], \"options\": {...}, \"id\": any},\n"
      "inputs and options as msum serve's POST /api/OP takes them (docs/cli.md). One line out per job, in input order:\n"
      "{\"line\": N, \"id\": ..., \"ok\": true, \"result\": what the verb prints with --format json} or {\"line\": N, \"id\": ...,\n"
      "\"ok\": false, \"status\": 400|422|503|500, \"error\": message, \"exit_code\": the verb's status, ...}. Blank lines are\n"
      "skipped. Exit status: 0 when every job succeeded, else the exit code of the first failed job.\n"
      "Example: msum batch jobs.jsonl -o results.jsonl --job-timeout 10");
  cmd->add_option("JOBS", args->jobs, "The jobs file, JSON lines ('-' or none: stdin)")->type_name("FILE");
  cmd->add_option("-o,--output", args->output, "Write the result lines to FILE instead of stdout")->type_name("FILE");
  cmd->add_option("--threads", args->threads, "Jobs run at once (0: one per core)")->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--job-timeout", args->job_timeout, "Seconds each job may run (reached: that job's line says so, status 503)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--job-max-memory", args->job_memory_mb, "Heap MB each job may hold (reached: as --job-timeout)")
      ->check(CLI::PositiveNumber);
  args->summary_option = cmd->add_flag("--summary,!--no-summary", args->summary,
                                       "Print a count of jobs and failures on stderr [default: only with -o]");
  return {cmd, [args] { return run_batch(*args); }};
}

}  // namespace msum::cli
