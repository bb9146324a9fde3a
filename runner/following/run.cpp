#include "runner/following/run.h"

#include <cstdio>

#include "runner/following/checkpoint.h"
#include "runner/following/experiment.h"
#include "runner/following/outputs.h"
#include "runner/output/run_folder.h"

namespace satsim::runner {

std::string run_following_scenario(const config::FollowingScenario& s, const RunRequest& request) {
  FollowingOptions fo = run_options<FollowingOptions>(request, s.output.checkpoint_every_s);
  FollowingCheckpoint state;
  if (request.resume != nullptr) {
    state = decode_following_checkpoint(request.resume->payload, checkpoint_state_path(request.out_dir).string(), s,
                                        request.out_dir);
    fo.resume = &state;
  }
  const FollowingResult r = run_following(s, fo);
  OutputSet files = following_outputs(s, r);
  files.add(kOriginFile, request.origin + "\n");
  replace_folder(request.out_dir, files);
  std::string text;
  char line[512];
  if (r.training) {
    std::snprintf(line, sizeof line,
                  "trained %.0f s on driver 0: %llu decisions, %llu collisions, policy applies force in %zu of 81 "
                  "states\n",
                  r.training->metrics.duration_s, static_cast<unsigned long long>(r.training->decisions),
                  static_cast<unsigned long long>(r.training->metrics.collisions),
                  static_cast<std::size_t>(r.policy.states_not_choosing(kNoForce)));
    text += line;
  }
  if (!r.subjects.empty()) {
    double hd = 0, pd = 0, hn = 0, pn = 0;
    int better = 0;
    for (const auto& sr : r.subjects) {
      hd += static_cast<double>(sr.haptic.danger_steps);
      pd += static_cast<double>(sr.passive.danger_steps);
      hn += static_cast<double>(sr.haptic.steps);
      pn += static_cast<double>(sr.passive.steps);
      better += sr.haptic.danger_fraction < sr.passive.danger_fraction ? 1 : 0;
    }
    const double h = hn > 0 ? hd / hn : 0, p = pn > 0 ? pd / pn : 0;
    std::snprintf(line, sizeof line,
                  "imminent danger (headway < %.2g s): haptic %.4f, passive %.4f, reduction %.1f %% "
                  "(Wilcoxon p = %.3g), %d of %zu subjects better\n",
                  s.phases.danger_headway_s, h, p, p > 0 ? 100.0 * (1.0 - h / p) : 0.0, r.wilcoxon.p_two_sided, better,
                  r.subjects.size());
    text += line;
  }
  std::snprintf(line, sizeof line, "wall %.1f s\n", r.wall_seconds);
  return text + line;
}

std::string describe_following_checkpoint_file(const config::FollowingScenario& s, const CheckpointFile& file,
                                               const std::string& path, const std::filesystem::path& out_dir) {
  return describe_following_checkpoint(decode_following_checkpoint(file.payload, path, s, out_dir), s);
}

}  // namespace satsim::runner
