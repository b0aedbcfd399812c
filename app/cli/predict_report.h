#pragma once
// What `predict` (and `validate`) report: the prediction with its budget and caveats, as text and
// JSON; the sea-state table.
#include <QJsonObject>
#include <optional>
#include <vector>

#include "cli_stand.h"
#include "program/roll_response.h"
#include "program/service_prediction.h"

namespace rb::cli {

// The prediction, its report and JSON: session/session_prediction.h (shared with the GUI).
using session::makePredictionReport;
using session::predictionJson;
using session::PredictionReport;

QJsonObject standJson(const StandRun& stand, const program::StandResponse& response);
void printStand(const StandRun& stand, const program::StandResponse& response);
void printPrediction(const PredictionReport& report);

// Hs 1..6 m (1 m steps) x Tp 6..14 s (1 s steps) for one ship.
struct SeaStateGrid {
  program::SeaModel model = program::SeaModel::Jonswap;
  double gamma = 3.3;
  program::RollModel roll;
};
struct SeaStateRow {
  double hs_m = 0.0, tp_s = 0.0;
  program::ServicePrediction prediction;
};
std::vector<SeaStateRow> seaStateTable(const program::StandResponse& response,
                                       const SeaStateGrid& grid);
QJsonObject seaStatesJson(const SeaStateGrid& grid, const std::vector<SeaStateRow>& rows);
void printSeaStates(const SeaStateGrid& grid, const std::vector<SeaStateRow>& rows);

}  // namespace rb::cli

namespace rb::cli {

// The stand against the field (`validate`, the demo): sigma of the multisine run, sigma of the
// field-replay run (their latest stored dynamic analyses, or analysed now), sigma predicted from
// the multisine's H for the field record (default: the replay run's own reference angle, what the
// stand reproduced), and their pairwise E_n = |a - b| / sqrt(Ua^2 + Ub^2).
struct Validation {
  qint64 multisineRun = 0, replayRun = 0;
  double multisine_deg = 0.0, multisineU_deg = 0.0;
  double replay_deg = 0.0, replayU_deg = 0.0;
  PredictionReport prediction;
  double enMultisineReplay = 0.0, enPredictionReplay = 0.0, enPredictionMultisine = 0.0;
};
Validation validateSession(const QString& session, qint64 multisineRun, qint64 replayRun,
                           const std::optional<Condition>& field);
QJsonObject validationJson(const Validation& v);
// Stores v in the session as a "validation" analysis on the replay run (the protocol's
// opinion, 7.8.7).
void storeValidation(const QString& session, const Validation& v, const QString& actor);
void printValidation(const Validation& v);

}  // namespace rb::cli
