#include "engine/design/command_proposer.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>

#include "engine/util/angles.h"
#include "engine/util/atomic_file.h"
#include "engine/util/subprocess.h"
#include "engine/util/user_error.h"

namespace squama {

namespace fs = std::filesystem;

namespace {

std::string clipped(const std::string& s, size_t n = 2000) {
  return s.size() <= n ? s : s.substr(0, n) + fmt::format("... ({} bytes)", s.size());
}

class CommandProposer final : public DesignMethod {
 public:
  explicit CommandProposer(CommandProposerSettings s) : s_(std::move(s)) {}

  std::vector<DesignVector> propose(int count, Rng&) override {
    std::vector<DesignVector> out;
    for (int k = 0; k < count; ++k) out.push_back(ask());
    return out;
  }

  void observe(const std::vector<DesignVector>& designs, const std::vector<double>& scores) override {
    for (size_t i = 0; i < designs.size(); ++i) {
      bool replaced = false;
      for (auto& [d, score] : history_)
        if (d == designs[i]) score = scores[i], replaced = true;  // a refreshed score
      if (!replaced) history_.emplace_back(designs[i], scores[i]);
    }
  }

  bool replayable() const override { return false; }

 private:
  DesignVector ask() {
    nlohmann::json history = nlohmann::json::array();
    nlohmann::json best = nullptr;
    double best_score = -INFINITY;
    for (const auto& [d, score] : history_) {
      history.push_back({{"orientation_deg", to_degrees(d)}, {"score", score}});
      if (score > best_score) best_score = score, best = history.back();
    }
    const nlohmann::json request = {
        {"format", "squama-proposer-1"},
        {"round", static_cast<int>(history_.size())},
        {"problem", s_.problem},
        {"free_links", s_.free_links},
        {"history", history},
        {"best", best},
        {"answer", "one JSON object {\"orientation_deg\": [one angle in degrees per free link, in free_links order]} "
                   "on stdout; higher scores are better"}};
    const std::string input = request.dump(1) + "\n";
    fs::create_directories(s_.work_dir);
    const int round = static_cast<int>(history_.size());
    std::string why;
    for (int attempt = 0; attempt <= s_.retries; ++attempt) {
      const SubprocessResult r = run_subprocess(s_.command, input, s_.timeout_s, 1 << 20, s_.work_dir);
      nlohmann::json log = {{"request", request}, {"attempt", attempt}, {"stdout", clipped(r.out, 65536)},
                            {"stderr", clipped(r.err, 65536)}, {"exit_code", r.exit_code}};
      try {
        if (!r.error.empty()) throw UserError("could not run it: " + r.error);
        if (r.timed_out) throw UserError(fmt::format("no answer within {} s (killed)", s_.timeout_s));
        if (r.signal != 0) throw UserError(fmt::format("killed by signal {}", r.signal));
        if (r.exit_code != 0)
          throw UserError(fmt::format("exit code {}{}", r.exit_code, r.err.empty() ? "" : ": " + clipped(r.err, 300)));
        if (r.output_truncated) throw UserError("more than 1 MiB on stdout");
        DesignVector d = parse_proposer_answer(r.out, static_cast<int>(s_.free_links.size()));
        log["verdict"] = "ok";
        log["orientation_deg"] = to_degrees(d);
        write_file_atomic(fs::path(s_.work_dir) / fmt::format("round_{}.json", round), log.dump(1) + "\n");
        return d;
      } catch (const UserError& e) {
        why = e.what();
        log["verdict"] = why;
        write_file_atomic(fs::path(s_.work_dir) / fmt::format("round_{}.json", round), log.dump(1) + "\n");
      }
    }
    throw UserError(fmt::format("design proposer '{}': round {}: no valid design after {} attempts; last: {} "
                                "(the exchange is in {}; the run resumes with --resume)",
                                s_.command, round, s_.retries + 1, why,
                                (fs::path(s_.work_dir) / fmt::format("round_{}.json", round)).string()));
  }

  CommandProposerSettings s_;
  std::vector<std::pair<DesignVector, double>> history_;
};

}  // namespace

DesignVector parse_proposer_answer(const std::string& text, int free_links) {
  // The last line that parses as a JSON object: a program may print chatter before it.
  nlohmann::json doc;
  bool found = false;
  size_t end = text.size();
  while (!found && end > 0) {
    const size_t start = text.rfind('\n', end - 1);
    const std::string line = text.substr(start == std::string::npos ? 0 : start + 1,
                                         end - (start == std::string::npos ? 0 : start + 1));
    doc = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    found = doc.is_object();
    if (start == std::string::npos) break;
    end = start;
  }
  if (!found) {
    doc = nlohmann::json::parse(text, nullptr, false);  // a multi-line object
    if (!doc.is_object()) throw UserError("stdout holds no JSON object (expected {\"orientation_deg\": [...]})");
  }
  if (!doc.contains("orientation_deg")) throw UserError("the answer has no \"orientation_deg\"");
  const nlohmann::json& a = doc["orientation_deg"];
  if (!a.is_array()) throw UserError("\"orientation_deg\" must be an array of numbers (degrees)");
  if (static_cast<int>(a.size()) != free_links)
    throw UserError(fmt::format("\"orientation_deg\" has {} values, expected {} (one per free link)", a.size(),
                                free_links));
  DesignVector d;
  for (size_t i = 0; i < a.size(); ++i) {
    if (!a[i].is_number()) throw UserError(fmt::format("orientation_deg[{}] is {}, not a number", i, a[i].dump()));
    const double v = a[i].get<double>();
    if (!std::isfinite(v) || std::abs(v) > 3600.0)
      throw UserError(fmt::format("orientation_deg[{}] = {} is not a finite angle within +-3600 deg", i, v));
    d.push_back(wrap_two_pi(deg_to_rad(v)));
  }
  return d;
}

std::unique_ptr<DesignMethod> make_command_proposer(const CommandProposerSettings& settings) {
  return std::make_unique<CommandProposer>(settings);
}

}  // namespace squama
