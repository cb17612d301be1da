#include <cstdint>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "varm/io/write/output.hpp"
#include "varm/io/run/srdf_run.hpp"

namespace varm::cli {

Command add_srdf_command(CLI::App& app) {
  struct Args {
    std::string arm;
    std::string out;
    std::string group;
    SelfPairSampling sampling;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "srdf", "An SRDF whose disable_collisions are found by sampling, as the MoveIt Setup Assistant does");
  cmd->add_option("ARM", args->arm, "A file (YAML or JSON) with an arm: block of a URDF arm, or - for standard input")
      ->required();
  cmd->add_option("--samples", args->sampling.samples,
                  "Random configurations within the limits for the 'Never' pairs (MSA's default)")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  cmd->add_option("--seed", args->sampling.seed, "Seed of the random configurations")->capture_default_str();
  cmd->add_option("--group", args->group,
                  "Name of the group (the chain base_link -> tip_link); default <robot>_arm after the URDF's <robot "
                  "name>, e.g. panda_arm");
  cmd->add_option("-o,--output", args->out, "Write the SRDF here (- or absent: standard output)");
  cmd->footer("Deterministic for a seed. Exit codes: 0 written, 2 invalid input or usage, 3 the output could not be "
              "written.");
  return {cmd, [args] {
            io::OutputSet outputs({args->arm});
            const size_t out = outputs.add("--output", args->out.empty() ? std::string("-") : args->out);
            const std::string command = "varm srdf " + args->arm + " --samples " +
                                        std::to_string(args->sampling.samples) + " --seed " +
                                        std::to_string(args->sampling.seed) +
                                        (args->group.empty() ? std::string() : " --group " + args->group);
            const io::SrdfRun run = io::generate_srdf(io::load_document(args->arm), args->arm, args->sampling, command, args->group);
            outputs.write(out, run.text);
            outputs.commit();
            int count[4] = {0, 0, 0, 0};
            for (const DisabledPair& p : run.pairs.disabled) ++count[static_cast<int>(p.reason)];
            std::cerr << "varm srdf: " << run.pairs.disabled.size() << " link pairs disabled (" << count[0]
                      << " Adjacent, " << count[1] << " Default, " << count[2] << " Always, " << count[3]
                      << " Never), " << run.pairs.checked.size() << " checked; " << run.pairs.configurations
                      << " configurations, geometry " << run.geometry << "\n";
            return 0;
          }};
}

}  // namespace varm::cli
