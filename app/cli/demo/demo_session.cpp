#include "demo/demo_session.h"

#include <QDate>

namespace rb::cli {

session::SessionMetadata demoMetadata(double tolerance_deg, double linearityTolerance) {
  session::SessionMetadata m;
  m.device.type = "electronic inclinometer";
  m.device.manufacturer = "RollBench simulator";
  m.device.model = "SIM-INCL (paper-like preset)";
  m.device.serial = "DEMO-0001";
  m.device.firmware = "emulated";
  m.device.description = "Simulated two-axis electronic inclinometer, TSS1 output at 50 Hz";
  m.device.condition = "simulated item, no physical condition";
  m.device.receivedDate = QDate::currentDate().toString(Qt::ISODate);
  m.device.tolerance_deg = tolerance_deg;
  m.device.workingBand = dsp::Band{0.03, 0.5};
  m.device.linearityTolerance = linearityTolerance;
  m.operatorName = "RollBench demo";
  m.customer = {"Demo customer", "Example Street 1, Example City", ""};
  m.lab = {"RollBench demonstration laboratory", "Simulated lab, no address", ""};
  m.testSite = "rollbench-devsim pseudo-terminals on this computer";
  m.stand = {
      "RollBench emulated roll stand", "EMU-STAND-1", "none (emulated stand)", "", "", "", 0.005};
  m.environment.notes = "simulation; no physical environment";
  m.profile = "demo: LMG1903 roll spectrum, paper linearity grid, 15 min dynamic run";
  return m;
}

}  // namespace rb::cli
