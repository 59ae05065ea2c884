#pragma once
// What learning adds, from run records: the same instances and seeds run several ways
// (`bench --ablation`): the model alone (td_learning=false, model_refit=false), the
// model refit from its trials (model_refit only), the model with TD (td_learning
// only), learning alone with no model prior (model_prior=false, the paper's setting)
// and both (the model, refit and TD). One row per family
// (or scene), split, backend, configuration, planner and the rest of the variant,
// with each mode's success and cost and a paired count of the runs that "both" wins
// or loses against each of the others (same instance, same seed).
#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

#include "experiment/record.h"

namespace anticipate::experiment {

// One way of learning, for `--ablation`: `id` is how a sweep names it (bench
// --ablation model-only,...), `title` how the tables and LearningMode() name it, and
// the three switches what every run of the mode sets.
struct AblationMode {
  const char* id;
  const char* title;
  const char* model_prior;  // value.model_prior.enabled
  const char* td_learning;  // trainer.td_learning
  const char* model_refit;  // trainer.model_refit
};
// In table order: model only, model + refit, model + TD, learning only, both.
const std::vector<AblationMode>& AblationModes();
// The modes `--ablation` runs when it names none.
const std::vector<std::string>& DefaultAblationModes();

// The learning mode, as the resolved settings say: in table order "model only",
// "model + refit", "model + TD", "learning only", "both"; or, left out of the table,
// "learning + refit" and "neither" (no model prior and no TD learning).
std::string LearningMode(const nlohmann::json& resolved_config);

// The --ablation variant component of each mode ("learning=model-only", ...). The
// report groups runs by their variant with this component taken out; the mode itself
// is read from the resolved settings, never from the label.
inline constexpr const char* kAblationLabelPrefix = "learning=";

// Rows only for groups where at least two modes ran. Runs on instances infeasible in
// the model are left out, as in the family report; so are runs that failed with an
// error and records that repeat a run already counted (both counted per mode).
std::vector<nlohmann::json> AblationRows(const std::vector<RunRecord>& records);
void PrintAblation(std::ostream& out, const std::vector<nlohmann::json>& rows);
std::string AblationMarkdown(const std::vector<nlohmann::json>& rows);

}  // namespace anticipate::experiment
