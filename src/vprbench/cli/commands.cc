#include "vprbench/cli/commands.h"

namespace vprbench::cli {

namespace {
std::vector<std::pair<CLI::App*, Action>>& actions() {
  static std::vector<std::pair<CLI::App*, Action>> list;
  return list;
}
}  // namespace

void register_commands(CLI::App& app) {
  add_eval_command(app, actions());
  add_compare_command(app, actions());
  add_compare_search_command(app, actions());
  add_invariance_command(app, actions());
  add_sweep_command(app, actions());
  add_timing_command(app, actions());
  add_gt_sweep_command(app, actions());
  add_techniques_command(app, actions());
  add_formats_command(app, actions());
  add_datasets_command(app, actions());
  add_download_command(app, actions());
  add_train_vocabulary_command(app, actions());
  add_train_regionvlad_vocabulary_command(app, actions());
  add_demo_command(app, actions());
  add_encode_command(app, actions());
  add_slurm_script_command(app, actions());
  add_make_dataset_command(app, actions());
  add_convert_command(app, actions());
  add_export_predictions_command(app, actions());
  add_report_command(app, actions());
}

std::string& invoked_command_line() {
  static std::string line;
  return line;
}

int run_selected() {
  for (auto& [sub, action] : actions())
    if (sub->parsed()) return action();
  return 1;
}

}  // namespace vprbench::cli
