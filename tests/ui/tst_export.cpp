// Export (issue 13, defect 9): a plot name without an extension takes the selected filter's;
// the exported image has no stale cursor read-out; the protocol's export appends ".pdf" and
// confirms it.
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QMouseEvent>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

#include "plots/plot_view.h"
#include "ui_test_support.h"
#include "wizard/protocol_page.h"

using namespace rb;

class TestExport : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase();
  void plotNameTakesTheFilterSuffix_data();
  void plotNameTakesTheFilterSuffix();
  void exportedImageHasNoCursorReadout();
  void protocolExportAppendsPdfAndConfirms();

 private:
  QTemporaryDir dir_;
};

void TestExport::initTestCase() {
  QVERIFY(dir_.isValid());
  test::isolateSettings(dir_);
}

void TestExport::plotNameTakesTheFilterSuffix_data() {
  QTest::addColumn<QString>("chosen");
  QTest::addColumn<QString>("filter");
  QTest::addColumn<QString>("written");
  const QString png = "PNG image (*.png)", svg = "SVG drawing (*.svg)",
                pdf = "PDF document (*.pdf)";
  QTest::newRow("bare, PNG") << "/tmp/psd" << png << "/tmp/psd.png";
  QTest::newRow("bare, SVG") << "/tmp/psd" << svg << "/tmp/psd.svg";
  QTest::newRow("bare, PDF") << "/tmp/psd" << pdf << "/tmp/psd.pdf";
  QTest::newRow("a dot in the name") << "/tmp/run.v2" << png << "/tmp/run.v2.png";
  QTest::newRow("own suffix kept") << "/tmp/psd.svg" << png << "/tmp/psd.svg";
  QTest::newRow("upper case kept") << "/tmp/psd.PDF" << png << "/tmp/psd.PDF";
}

void TestExport::plotNameTakesTheFilterSuffix() {
  QFETCH(QString, chosen);
  QFETCH(QString, filter);
  QFETCH(QString, written);
  QCOMPARE(ui::PlotView::exportPath(chosen, filter), written);
}

void TestExport::exportedImageHasNoCursorReadout() {
  ui::PlotView plot;
  plot.setLabels("time, s", "angle, °");
  plot.addLine("x", Qt::blue);
  std::vector<double> t, x;
  for (int i = 0; i < 200; ++i) t.push_back(i * 0.05), x.push_back(std::sin(i * 0.05));
  plot.setLineData(0, t, x);
  plot.fitToData();
  plot.resize(640, 420);
  plot.show();
  QVERIFY(QTest::qWaitForWindowExposed(&plot));
  plot.replot();
  const QString clean = dir_.filePath("clean.png"), moved = dir_.filePath("moved.png");
  QVERIFY(plot.exportTo(clean, 640, 420));
  // The mouse over the plot: the read-out shows on screen ...
  const QPointF centre = plot.axisRect()->rect().center();
  QMouseEvent move(QEvent::MouseMove, centre, plot.mapToGlobal(centre), Qt::NoButton, Qt::NoButton,
                   Qt::NoModifier);
  QApplication::sendEvent(&plot, &move);
  QVERIFY(plot.cursorShown());
  // ... and not in the file: the two images are the same pixel for pixel.
  QVERIFY(plot.exportTo(moved, 640, 420));
  const QImage a(clean), b(moved);
  QVERIFY(!a.isNull() && !b.isNull());
  QCOMPARE(a.size(), b.size());
  QVERIFY(a == b);
  QVERIFY(plot.cursorShown());  // back on screen after the export
}

void TestExport::protocolExportAppendsPdfAndConfirms() {
  const QString source = dir_.filePath("issued.pdf");
  {
    QFile f(source);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("%PDF-1.7\n% a protocol's bytes\n%%EOF\n");
  }
  ui::TestContext context;
  context.protocolPath = source;
  ui::ProtocolPage page(context, {});
  QSignalSpy exported(&page, &ui::ProtocolPage::exported);
  page.exportTo(dir_.filePath("for the customer"));
  QVERIFY(exported.wait(10000));
  const QString written = dir_.filePath("for the customer.pdf");
  QCOMPARE(exported.at(0).at(0).toString(), written);
  QFile copy(written), original(source);
  QVERIFY(copy.open(QIODevice::ReadOnly) && original.open(QIODevice::ReadOnly));
  QCOMPARE(copy.readAll(), original.readAll());
  QVERIFY(!QFile::exists(dir_.filePath("for the customer")));
  const QString shown = test::child<QLabel>(&page, "exportStatus")->text();
  QVERIFY2(shown.contains("Exported to") && shown.contains("for the customer.pdf"),
           qPrintable(shown));
}

QTEST_MAIN(TestExport)
#include "tst_export.moc"
