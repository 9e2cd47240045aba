#pragma once
#include <functional>

#include <CLI/CLI.hpp>

namespace vprbench::cli {

// Each subcommand lives in its own file and adds itself here: add_<name>_command(app) returns the action
// to run when that subcommand was chosen.
using Action = std::function<int()>;
void register_commands(CLI::App& app);
int run_selected();
// The command line as typed, for results that say how they were made (set by main).
std::string& invoked_command_line();

void add_techniques_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_formats_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_report_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_compare_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_compare_search_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_eval_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_invariance_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_sweep_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_timing_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_gt_sweep_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_train_vocabulary_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_train_regionvlad_vocabulary_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_demo_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_convert_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_export_predictions_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_datasets_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_download_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_encode_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_slurm_script_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);
void add_make_dataset_command(CLI::App& app, std::vector<std::pair<CLI::App*, Action>>& actions);

}  // namespace vprbench::cli
