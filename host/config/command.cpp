// `vlp config --from-words WORDS... [--out receiver.toml]`: the firmware's
// config words -> receiver.toml; `vlp config --to-words receiver.toml`: the
// words the firmware takes for it (docs/receiver-toml.md). Both validate.
#include <memory>
#include <string>
#include <vector>

#include "vlp/common/command_registry.h"
#include "vlp/common/error.h"
#include "vlp/common/output_file.h"
#include "vlp/config/receiver_toml.h"

namespace {

struct ConfigArgs {
  std::vector<std::string> from_words;
  std::string to_words;
  std::string out;
};

void Run(const ConfigArgs& a) {
  vlp::OutputFile out(a.out, {a.to_words});
  if (!a.from_words.empty()) {
    std::string words;
    for (const auto& w : a.from_words) words += w + " ";
    const vlp::config::ReceiverParams p = vlp::config::ParseReceiverWordsText(words, "config words");
    vlp::config::CheckParams(p, "config words");
    out.stream() << vlp::config::ReceiverTomlText(p);
  } else {
    const vlp::config::ReceiverToml t = vlp::config::LoadReceiverToml(a.to_words);
    if (!t.sample_rate_given)
      throw vlp::Error(a.to_words, "sample_rate_hz: missing (the firmware's words need the rate, fs=)");
    vlp::config::CheckParams(t.params, a.to_words);
    out.stream() << vlp::config::ReceiverWordsText(t.params) << '\n';
  }
  out.Commit();
  vlp::FlushStdout();
}

const vlp::CommandRegistrar kRegistrar("config", [](CLI::App& app) {
  auto args = std::make_shared<ConfigArgs>();
  auto* sub = app.add_subcommand(
      "config", "Convert between the firmware's config words and receiver.toml (docs/receiver-toml.md)");
  auto* from = sub->add_option("--from-words", args->from_words,
                               "config words (key=value ...; one argument or several) -> receiver.toml")
                   ->expected(1, -1);
  auto* to = sub->add_option("--to-words", args->to_words, "receiver.toml -> one line of config words");
  from->excludes(to);
  sub->add_option("--out", args->out, "output file (default: stdout)");
  sub->callback([args, from, to] {
    if (from->count() == 0 && to->count() == 0) throw vlp::Error("vlp config", "give --from-words or --to-words");
    Run(*args);
  });
});

}  // namespace
