#include "benchmarks/harness.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "benchmarks/episodes_csv.h"
#include "benchmarks/report.h"
#include "benchmarks/result_tables.h"
#include "core/atomic_file.h"
#include "core/random_stream.h"
#include "core/version.h"

namespace unipoint {
namespace fs = std::filesystem;
namespace {

std::string key_text(const EpisodeKey& k) {
  return k.method + "/" + k.condition + "/" + k.terrain + "/L" + std::to_string(k.level) + "/s" +
         std::to_string(k.seed) + "/e" + std::to_string(k.env) + "/r" + std::to_string(k.rollout);
}

double now_s() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

nlohmann::json read_json(const fs::path& path) {
  try {
    return nlohmann::json::parse(read_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": not valid JSON: " + e.what());
  }
}

fs::path state_file(int shard_index, int shard_count) {
  return shard_count == 1 ? fs::path("run_state.json")
                          : fs::path("run_state.shard-" + std::to_string(shard_index) + "-of-" +
                                     std::to_string(shard_count) + ".json");
}

}  // namespace

fs::path episodes_file_name(int shard_index, int shard_count) {
  if (shard_count == 1) return "episodes.csv";
  return "episodes.shard-" + std::to_string(shard_index) + "-of-" + std::to_string(shard_count) +
         ".csv";
}

// a fingerprint as it is stored: 16 hex digits
std::string hex16(std::uint64_t h) {
  char buf[20];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string protocol_fingerprint(const Protocol& protocol) {
  std::uint64_t h = mix64(protocol.run_seed);
  for (const EpisodeSpec& s : plan_episodes(protocol)) {
    h = mix64(h ^ s.episode_seed);
    for (char c : s.key.method) h = mix64(h ^ static_cast<unsigned char>(c));
  }
  h = mix64(h ^ static_cast<std::uint64_t>(protocol.command_vx_mps * 1e6));
  // where each method's policy comes from: resuming with another checkpoint would mix two runs
  for (const MethodSpec& m : protocol.methods) {
    for (char c : m.spec) h = mix64(h ^ static_cast<unsigned char>(c));
  }
  // each condition's name and what it does to the sensors: the episode seeds no longer carry
  // it (conditions are paired), and a condition whose values changed would mix two runs. The
  // default condition adds nothing, so a protocol without conditions (quick, flat) keeps the
  // fingerprint it had before session 15 and its runs still resume.
  for (const EvalCondition& c : protocol.conditions) {
    if (c.name == EvalCondition{}.name && !c.degradation_set) continue;
    for (char ch : c.name) h = mix64(h ^ static_cast<unsigned char>(ch));
    h = mix64(h ^ static_cast<std::uint64_t>(c.degradation_set));
    h = fold_degradation_fingerprint(h, c.degradation);
  }
  // an exact setting's values and direction (its name is already in the episode seeds)
  for (const ExactSetting& s : protocol.settings) {
    for (double v : s.values) h = mix64(h ^ static_cast<std::uint64_t>(std::llround(v * 1e9)));
    h = mix64(h ^ static_cast<std::uint64_t>(s.backward));
  }
  return hex16(h);
}

std::string env_config_fingerprint(const fs::path& env_config) {
  if (env_config.empty()) return "";
  std::uint64_t h = mix64(0);
  for (char c : read_file(env_config)) h = mix64(h ^ static_cast<unsigned char>(c));
  return hex16(h);
}

HarnessResult run_benchmark(const Protocol& protocol, const RunnerFactory& make_runner,
                            const HarnessOptions& options) {
  const double start = now_s();
  if (options.threads < 1) throw std::invalid_argument("--threads: expected at least 1");
  const std::vector<EpisodeSpec> plan =
      shard_of(plan_episodes(protocol), options.shard_index, options.shard_count);
  const std::string fingerprint = protocol_fingerprint(protocol);
  const std::string env_fingerprint = env_config_fingerprint(options.env_config);
  const std::string env_name = options.env_config.empty() ? "the default environment"
                                                          : "env config " + options.env_config.string();

  HarnessResult result;
  result.planned = plan.size();
  result.episodes_file = options.out_dir / episodes_file_name(options.shard_index, options.shard_count);
  const fs::path state_path = options.out_dir / state_file(options.shard_index, options.shard_count);

  // what was finished before: only with --resume, and only for the same protocol
  std::map<EpisodeKey, EpisodeRecord> done;
  if (fs::exists(result.episodes_file)) {
    if (!options.resume) {
      throw std::runtime_error(result.episodes_file.string() +
                               ": results already exist; pass --resume to continue that run or "
                               "choose another --out");
    }
    if (!fs::exists(state_path)) {
      throw std::runtime_error(state_path.string() + ": missing; cannot tell which protocol " +
                               result.episodes_file.string() + " belongs to");
    }
    const nlohmann::json state = read_json(state_path);
    if (state.value("fingerprint", "") != fingerprint) {
      throw std::runtime_error(result.episodes_file.string() + ": was produced by protocol '" +
                               state.value("protocol", "?") +
                               "' with a different episode plan; refusing to resume into it");
    }
    // a run before session 22 recorded no environment: it ran in the default one
    if (state.value("env_config_fingerprint", "") != env_fingerprint) {
      const std::string was = state.value("env_config", "");
      throw std::runtime_error(result.episodes_file.string() + ": was run in " +
                               (was.empty() ? "the default environment" : "env config " + was) +
                               ", not in " + env_name +
                               " (or that file has changed since); refusing to resume into it");
    }
    std::set<EpisodeKey> planned;
    for (const auto& s : plan) planned.insert(s.key);
    for (EpisodeRecord& r : read_episodes_csv(result.episodes_file)) {
      if (!planned.count(r.key)) {
        throw std::runtime_error(result.episodes_file.string() + ": episode " + key_text(r.key) +
                                 " is not in this protocol's plan");
      }
      done.emplace(r.key, std::move(r));
    }
  }
  result.already_done = done.size();

  std::vector<const EpisodeSpec*> todo;
  for (const auto& s : plan) {
    if (!done.count(s.key)) todo.push_back(&s);
  }

  fs::create_directories(options.out_dir);
  {
    nlohmann::json state = {{"protocol", protocol.name},
                            {"fingerprint", fingerprint},
                            {"env_config", options.env_config.string()},
                            {"env_config_fingerprint", env_fingerprint},
                            {"shard_index", options.shard_index},
                            {"shard_count", options.shard_count},
                            {"planned", plan.size()}};
    write_file_atomic(state_path, state.dump(2) + "\n");
  }

  // workers take episodes in plan order; whichever worker completes the N-th episode since the
  // last checkpoint writes the file, so a crash loses at most N episodes whatever the scheduling
  std::mutex mutex;        // guards the fields below and the progress reporter
  std::mutex write_mutex;  // serializes file writes; a stale snapshot never overwrites a newer one
  std::size_t next = 0, finished = 0, since_checkpoint = 0;
  std::uint64_t snapshot_seq = 0, written_seq = 0;
  std::vector<EpisodeRecord> fresh;
  std::exception_ptr worker_error;
  const auto stop_requested = [&] { return options.stop && options.stop->load(); };

  ProgressReporter progress("bench " + protocol.name, plan.size(), std::cerr, options.progress);
  progress.advance(done.size());

  // call with `mutex` held; returns with it held
  const auto checkpoint = [&](std::unique_lock<std::mutex>& lock) {
    for (auto& r : fresh) done.emplace(r.key, std::move(r));
    fresh.clear();
    since_checkpoint = 0;
    std::vector<EpisodeRecord> all;
    all.reserve(done.size());
    for (const auto& [k, r] : done) all.push_back(r);
    const std::uint64_t seq = ++snapshot_seq;
    lock.unlock();
    {
      std::lock_guard<std::mutex> w(write_mutex);
      if (seq > written_seq) {
        write_episodes_csv(result.episodes_file, std::move(all));
        written_seq = seq;
      }
    }
    lock.lock();
  };

  const auto work = [&](int w) {
    std::unique_ptr<EpisodeRunner> runner;
    try {
      runner = make_runner(w);
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex);
      if (!worker_error) worker_error = std::current_exception();
      return;
    }
    for (;;) {
      const EpisodeSpec* spec = nullptr;
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (next >= todo.size() || stop_requested() || worker_error) return;
        spec = todo[next++];
      }
      EpisodeRecord rec;
      try {
        rec = runner->run(*spec);
      } catch (const std::exception& e) {
        rec = EpisodeRecord{};
        rec.outcome = EpisodeEnd::kSimFault;
        rec.note = std::string("runner error: ") + e.what();
      }
      rec.key = spec->key;  // the harness owns the key
      std::unique_lock<std::mutex> lock(mutex);
      fresh.push_back(std::move(rec));
      ++finished;
      progress.advance(1);
      if (++since_checkpoint >= options.checkpoint_every) {
        try {
          checkpoint(lock);
        } catch (...) {
          if (!worker_error) worker_error = std::current_exception();
          return;
        }
      }
    }
  };

  const int threads = std::max(1, std::min<int>(options.threads, static_cast<int>(todo.size())));
  if (!todo.empty()) {
    std::vector<std::thread> pool;
    for (int w = 1; w < threads; ++w) pool.emplace_back(work, w);
    work(0);  // the calling thread is worker 0
    for (auto& t : pool) t.join();
  }
  {
    std::unique_lock<std::mutex> lock(mutex);
    checkpoint(lock);
  }
  progress.finish();
  if (worker_error) std::rethrow_exception(worker_error);

  result.ran = finished;
  result.interrupted = done.size() < plan.size();
  result.wall_s = now_s() - start;

  if (!result.interrupted && options.shard_count == 1) {
    std::vector<EpisodeRecord> all;
    for (const auto& [k, r] : done) all.push_back(r);
    write_run_outputs(protocol, options, std::move(all), result.wall_s);
  }
  return result;
}

void write_run_outputs(const Protocol& protocol, const HarnessOptions& options,
                       std::vector<EpisodeRecord> records, double wall_s, int ranks) {
  // the tables see the records exactly as episodes.csv holds them (fixed decimals), so fresh,
  // resumed, merged and gathered records give the same bytes
  const std::string text = format_episodes_csv(std::move(records));
  std::istringstream in(text);
  const std::vector<EpisodeRecord> all = parse_episodes_csv(in, "episodes.csv");
  write_file_atomic(options.out_dir / "episodes.csv", text);
  write_result_tables(options.out_dir, all);
  write_report(options.out_dir, protocol.name, protocol.description, protocol.methods, all);
  // a resumed run's manifest counts the wall time of every invocation that completed it
  double wall_total = wall_s;
  const fs::path manifest = options.out_dir / "manifest.json";
  if (options.resume && fs::exists(manifest)) {
    wall_total += read_json(manifest).value("wall_time_s", 0.0);
  }
  write_manifest(options.out_dir, protocol, protocol_fingerprint(protocol), options.threads,
                 wall_total, all.size(), ranks, options.env_config,
                 env_config_fingerprint(options.env_config));
}

std::size_t merge_runs(const std::vector<fs::path>& run_dirs, const fs::path& out_dir) {
  std::map<EpisodeKey, EpisodeRecord> merged;
  std::string protocol_name, fingerprint;
  std::size_t files = 0;
  for (const fs::path& dir : run_dirs) {
    if (!fs::is_directory(dir)) throw std::runtime_error(dir.string() + ": not a run folder");
    for (const auto& entry : fs::directory_iterator(dir)) {
      const std::string name = entry.path().filename().string();
      if (name.rfind("episodes", 0) != 0 || entry.path().extension() != ".csv") continue;
      ++files;
      for (EpisodeRecord& r : read_episodes_csv(entry.path())) {
        const auto [it, inserted] = merged.emplace(r.key, r);
        if (!inserted && format_episodes_csv({it->second}) != format_episodes_csv({r})) {
          throw std::runtime_error(entry.path().string() + ": episode " + key_text(r.key) +
                                   " disagrees with the same episode in another shard");
        }
      }
    }
  }
  if (files == 0) throw std::runtime_error("merge: no episodes*.csv files in the given folders");
  std::vector<EpisodeRecord> all;
  for (const auto& [k, r] : merged) all.push_back(r);
  write_episodes_csv(out_dir / "episodes.csv", all);
  write_result_tables(out_dir, all);
  write_report(out_dir, "merged", "merged from " + std::to_string(files) + " shard files", {}, all);
  return all.size();
}

}  // namespace unipoint
