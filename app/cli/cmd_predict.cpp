// rollbench-cli predict: the sensor's error in service, predicted from a stand run for a field
// record, a roll spectrum or a sea state (program/service_prediction.h).
#include <QJsonArray>
#include <cmath>
#include <cstdio>

#include "cli_stand.h"
#include "commands.h"
#include "dsp/error.h"
#include "json/uncertainty_json.h"
#include "predict_report.h"
#include "program/roll_response.h"
#include "session/session_reader.h"

namespace rb::cli {
namespace {

const char* kSynopsis =
    "rollbench-cli predict (--reference REF.csv --device DEV.csv | --session S.rbsession "
    "[--run ID])\n"
    "    (--field FIELD.csv [--column NAME] [--time-column NAME] | --spectrum SPECTRUM.csv\n"
    "     | --model pm|jonswap --hs M --tp S [--gamma G] --roll-period S --roll-damping Z)\n"
    "    [--stand-lever-arm M --ship-lever-arm M] [--sea-states] [--json]";

void declareOptions(CommandLine& cl) {
  cl.addValue("reference", "REF.csv", "stand run: the stand's angle (CSV with time)");
  cl.addValue("device", "DEV.csv", "stand run: the sensor's output (CSV with time)");
  cl.addValue("reference-column", "NAME", "angle column of the reference file");
  cl.addValue("device-column", "NAME", "angle column of the device file");
  cl.addValue("session", "S.rbsession", "stand run from a session");
  cl.addValue("run", "ID", "the session's run (default: its last dynamic run)");
  cl.addValue("field", "FIELD.csv", "condition: a field roll record");
  cl.addValue("column", "NAME", "roll column of the field record");
  cl.addValue("time-column", "NAME", "time column of the field record");
  cl.addValue("spectrum", "SPECTRUM.csv",
              "condition: a roll PSD (frequency_hz,density_deg2_per_hz)");
  cl.addValue("model", "pm|jonswap", "condition: a sea model and the ship's roll response");
  cl.addValue("hs", "M", "significant wave height");
  cl.addValue("tp", "S", "peak period of the sea");
  cl.addValue("gamma", "G", "JONSWAP peak enhancement (default 3.3)");
  cl.addValue("roll-period", "S", "the ship's natural roll period");
  cl.addValue("roll-damping", "Z", "the ship's roll damping ratio, 0 < Z < 1");
  cl.addValue("stand-lever-arm", "M", "the sensor's height above the roll axis on the stand");
  cl.addValue("ship-lever-arm", "M",
              "its height above the ship's roll axis: H is moved from the one to the other");
  cl.addFlag("sea-states", "also the table over Hs 1..6 m and Tp 6..14 s");
  cl.addFlag("json", "print one JSON object");
}

StandRun standFrom(const CommandLine& cl) {
  const bool files = cl.isSet("reference") || cl.isSet("device");
  if (files == cl.isSet("session"))
    throw CliError("name the stand run: --reference and --device, or --session");
  if (!files) {
    std::optional<qint64> run;
    if (cl.isSet("run")) {
      const auto v = cl.number("run");
      if (!v || *v < 1 || *v != std::floor(*v)) throw CliError("--run must be a run id");
      run = static_cast<qint64>(*v);
    }
    return standFromSession(cl.value("session"), run);
  }
  return standFromFiles(cl);
}

SeaStateGrid gridFrom(const CommandLine& cl) {
  SeaStateGrid g;
  if (!cl.isSet("roll-period") || !cl.isSet("roll-damping"))
    throw CliError("--sea-states needs --roll-period and --roll-damping");
  g.roll = {*cl.number("roll-period"), *cl.number("roll-damping"), 1.0};
  if (cl.value("model") == "pm") g.model = program::SeaModel::PiersonMoskowitz;
  g.gamma = cl.number("gamma").value_or(3.3);
  return g;
}

// --stand-lever-arm with --ship-lever-arm; without them, a session's own lever arms (metadata).
session::LeverArms leverArmsFrom(const CommandLine& cl) {
  if (cl.isSet("stand-lever-arm") != cl.isSet("ship-lever-arm"))
    throw CliError("--stand-lever-arm and --ship-lever-arm go together");
  if (!cl.isSet("stand-lever-arm"))
    return cl.isSet("session")
               ? session::leverArmsOf(session::SessionReader(cl.value("session")).metadata())
               : session::LeverArms{};
  const auto a = cl.number("stand-lever-arm"), b = cl.number("ship-lever-arm");
  if (!a || !b || !session::validLeverArm(*a) || !session::validLeverArm(*b))
    throw CliError("--stand-lever-arm and --ship-lever-arm are heights in m, within +-100");
  return {*a, *b};
}

QJsonValue optional(const std::optional<double>& v) {
  return v ? QJsonValue(*v) : QJsonValue();
}

}  // namespace

int runPredict(const QStringList& args) {
  CommandLine cl("predict", kSynopsis);
  declareOptions(cl);
  if (!cl.parse(args)) return kOk;
  const StandRun stand = standFrom(cl);
  const Condition condition = conditionFrom(cl);
  program::StandResponse response = responseOf(stand);
  const auto arms = leverArmsFrom(cl);
  const bool moved = session::applyLeverArms(response, arms, stand.source);
  PredictionReport report;
  try {
    report = makePredictionReport(response, condition, stand.linearity);
  } catch (const rb::Error& e) {
    throw CliError(condition.source.toStdString() + ": " + e.what());
  }
  std::optional<std::vector<SeaStateRow>> table;
  std::optional<SeaStateGrid> grid;
  if (cl.isSet("sea-states")) {
    grid = gridFrom(cl);
    table = seaStateTable(response, *grid);
  }
  if (cl.isSet("json")) {
    QJsonObject o = predictionJson(report);
    o["stand"] = standJson(stand, response);
    o["lever_arm"] = QJsonObject{{"stand_m", optional(arms.stand_m)},
                                 {"ship_m", optional(arms.ship_m)},
                                 {"applied", moved},
                                 {"from", cl.isSet("stand-lever-arm") ? "options"
                                          : cl.isSet("session")       ? "session"
                                                                      : "none"}};
    if (table) o["sea_states"] = seaStatesJson(*grid, *table);
    printJson(o);
  } else {
    printStand(stand, response);
    if (moved)
      std::printf("Lever arm  H moved from %.3f m above the roll axis (stand) to %.3f m (ship)\n",
                  *arms.stand_m, *arms.ship_m);
    printPrediction(report);
    if (table) printSeaStates(*grid, *table);
  }
  return kOk;
}

}  // namespace rb::cli
