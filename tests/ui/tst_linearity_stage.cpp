// The linearity stage (issue 13, defect 5): the whole grid is checked against the stand's limits
// before the first point runs, and a point it cannot move is refused by name (it ran several
// points, then failed with "synthesizeProgram(): …"); a progress bar, an ETA and a Stop; and the
// K chart keeps its two axes from point to point.
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QtTest>

#include "ui_test_support.h"

using namespace rb;

class TestLinearityStage : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void gridBeyondTheLimitsIsRefusedBeforeTheFirstPoint_data();
  void gridBeyondTheLimitsIsRefusedBeforeTheFirstPoint();
  void progressEtaAndStop();
  void trialRunHasProgressAndStop();
  void kChartKeepsItsAxes();
  void requiredFieldMessageGoesWhenFilled();

 private:
  QTemporaryDir dir_;
};

void TestLinearityStage::initTestCase() {
  QVERIFY(dir_.isValid());
  test::isolateSettings(dir_);
}

void TestLinearityStage::gridBeyondTheLimitsIsRefusedBeforeTheFirstPoint_data() {
  // The default stand: ±30°, 30°/s, 60°/s², 0–2 Hz. A harmonic A sin(2πt/T) needs A of angle,
  // 2πA/T of rate and (2π/T)²A of acceleration.
  QTest::addColumn<QString>("periods");
  QTest::addColumn<QString>("amplitudes");
  QTest::addColumn<QStringList>("named");
  QTest::newRow("angle") << "3, 5, 7, 10"
                         << "2, 5, 50" << QStringList{"T = 3 s, A = ±50°", "±50.0°", "±30°"};
  // 2π·10/2 = 31.4°/s.
  QTest::newRow("rate") << "10, 2"
                        << "10" << QStringList{"T = 2 s, A = ±10°", "31.4°/s", "30°/s"};
  // (2π/1)²·2 = 79°/s² at a rate of 12.6°/s.
  QTest::newRow("acceleration") << "1"
                                << "2" << QStringList{"T = 1 s, A = ±2°", "acceleration", "60°/s²"};
  QTest::newRow("frequency") << "0.4"
                             << "0.1" << QStringList{"T = 0.4 s", "0–2 Hz"};
}

void TestLinearityStage::gridBeyondTheLimitsIsRefusedBeforeTheFirstPoint() {
  QFETCH(QString, periods);
  QFETCH(QString, amplitudes);
  QFETCH(QStringList, named);
  hw::TestLifecycle test;
  ui::TestWizard wizard(test, {}, dir_.filePath("sessions"));
  ui::LinearityPage* page = wizard.linearityPage();
  page->setGrid(periods, amplitudes, 2);
  page->run();
  QVERIFY(!page->running());
  QVERIFY(!test.runLive());
  for (const QString& part : named)
    QVERIFY2(page->problem().contains(part), qPrintable(page->problem()));
  QVERIFY(page->problem().contains("Nothing was run"));
  QVERIFY(page->table().points.empty());
}

void TestLinearityStage::progressEtaAndStop() {
  test::ShownWizard shown(dir_.filePath("sessions"));
  ui::TestWizard& wizard = shown.wizard;
  QVERIFY(test::passSetup(wizard, 5, 50));
  QVERIFY(test::passConditions(wizard, 120, 8));
  QVERIFY(test::passRest(wizard));
  QCOMPARE(wizard.currentId(), int(ui::TestWizard::Linearity));
  ui::LinearityPage* page = wizard.linearityPage();
  auto* progress = test::child<QProgressBar>(page, "linearityProgress");
  auto* stop = test::child<QPushButton>(page, "stopLinearity");
  auto* eta = test::child<QLabel>(page, "linearityEta");
  QVERIFY(!stop->isEnabled());
  // Two points of 3 s × (20 cycles + 2 ramps) = 66 s each: 132 s of device time at 5×, 26 s.
  page->setGrid("3", "2, 5", 20);
  page->run();
  QVERIFY(page->running());
  QVERIFY(stop->isEnabled());
  QCOMPARE(progress->maximum(), 2);
  QCOMPARE(progress->value(), 0);
  QVERIFY2(eta->text().contains("Point 1 of 2; about 0:27 left"), qPrintable(eta->text()));
  stop->click();
  QTRY_VERIFY_WITH_TIMEOUT(!page->running(), 60000);
  QVERIFY2(page->problem().contains("stopped by the operator"), qPrintable(page->problem()));
  QVERIFY(!stop->isEnabled());
  QVERIFY(eta->text().isEmpty());
  QVERIFY(!page->isComplete());
}

void TestLinearityStage::trialRunHasProgressAndStop() {
  test::ShownWizard shown(dir_.filePath("sessions"));
  ui::TestWizard& wizard = shown.wizard;
  QVERIFY(test::passSetup(wizard, 5, 50));
  QVERIFY(test::passConditions(wizard, 300, 8));
  ui::ProgramPage* page = wizard.programPage();
  auto* stop = test::child<QPushButton>(page, "stopTrial");
  auto* progress = test::child<QProgressBar>(page, "trialProgress");
  QVERIFY(!stop->isEnabled());
  test::child<QPushButton>(page, "trial")->click();
  QVERIFY(page->trialRunning());
  QVERIFY(stop->isEnabled());
  // 300 s of program at 5×: a minute of host time, so the bar moves before the Stop.
  QTRY_VERIFY_WITH_TIMEOUT(progress->value() > 0, 60000);
  QVERIFY2(progress->format().contains("left in this trial run"), qPrintable(progress->format()));
  stop->click();
  QTRY_VERIFY_WITH_TIMEOUT(!page->trialRunning() && !stop->isEnabled(), 60000);
  QVERIFY2(page->problem().contains("stopped by the operator"), qPrintable(page->problem()));
}

void TestLinearityStage::kChartKeepsItsAxes() {
  ui::LinearityChart chart;
  const auto table = [](int points) {
    QJsonArray list;
    for (int i = 0; i < points; ++i)
      list.append(QJsonObject{
          {"period_s", 3.0 + 2 * i}, {"amplitude_deg", 5.0}, {"gain", 0.996}, {"pass", true}});
    return QJsonObject{{"tolerance", 0.01}, {"points", list}};
  };
  chart.setTable(table(1));
  const QList<QAbstractAxis*> first = chart.chart()->axes();
  QCOMPARE(first.size(), 2);
  for (int n = 2; n <= 4; ++n) {
    chart.setTable(table(n));
    // The same two axes, not two new ones beside two removed ones.
    QCOMPARE(chart.chart()->axes(), first);
    QCOMPARE(chart.axisCount(), 2);
  }
  // x spans the periods 3 .. 9 s with half a second either side.
  auto* x = qobject_cast<QValueAxis*>(chart.chart()->axes(Qt::Horizontal).value(0));
  QVERIFY(x);
  QCOMPARE(x->min(), 2.5);
  QCOMPARE(x->max(), 9.5);
}

// Issue 13, defect 10: a validation message stayed up after the fields were fixed.
void TestLinearityStage::requiredFieldMessageGoesWhenFilled() {
  hw::TestLifecycle test;
  ui::TestWizard wizard(test, {}, dir_.filePath("sessions"));
  ui::LinearityPage* page = wizard.linearityPage();
  page->setGrid("", "", 4);
  page->run();
  QVERIFY2(page->problem().contains("Periods") && page->problem().contains("Amplitudes"),
           qPrintable(page->problem()));
  test::child<QLineEdit>(page, "periods")->setText("3, 5");
  QVERIFY2(!page->problem().contains("Periods") && page->problem().contains("Amplitudes"),
           qPrintable(page->problem()));
  test::child<QLineEdit>(page, "amplitudes")->setText("2");
  QVERIFY2(page->problem().isEmpty(), qPrintable(page->problem()));
  // Any other problem stays until the page says otherwise.
  page->setGrid("3, x", "2", 4);
  page->run();
  QVERIFY(page->problem().contains("positive numbers"));
  test::child<QLineEdit>(page, "amplitudes")->setText("2, 5");
  QVERIFY(page->problem().contains("positive numbers"));
}

QTEST_MAIN(TestLinearityStage)
#include "tst_linearity_stage.moc"
