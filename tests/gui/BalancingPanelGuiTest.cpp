/// Drives the real Balancing panel with QTest, as a person at the rig would: the three runs of a
/// two-plane balancing (reference, 0.8 g trial in hole 2 of disk 1, 0.8 g trial in hole 12 of
/// disk 2) typed in as vector tables, the method chosen, Compute clicked. The runs are simulated
/// on the shipped fitted RK 4 twin by the full finite-element harmonic solution
/// (tests/balancing/SimulatedRig.h) with a known unbalance (36 g mm at 50 deg on disk 1, 21 g mm
/// at -140 deg on disk 2, hole-scale angles counted against the rotation, keyphasor offset
/// 122.9 deg as fitted on the campaign), so the screws the panel lists can be mounted on the
/// same simulated rig: issue 12 asks for at least 95 % of the 1X removed. The session is saved
/// in the project and restores into a new panel; a bad screw mass is refused naming its row.
/// With ROTORTWIN_SCREENSHOT_DIR set, the panel is saved as balancing-panel.png.
#include "GuiTestSupport.h"
#include "TestSupport.h"
#include "balancing/SimulatedRig.h"

#include "io/VectorTable.h"
#include "model/ModelFile.h"
#include "workbench/BalancingPanel.h"
#include "workbench/ProjectDocument.h"
#include "workbench/WorkbenchApplication.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QVBoxLayout>

using namespace rotortwin;
using namespace rotortwin::workbench;
namespace sb = rotortwin::sim::balancing;
using Complex = std::complex<double>;

namespace
{
const QString kModel = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-two-disk-fitted.rotor.json");
const sb::BalancingFrame kFrame{ sb::AngleSense::AgainstRotation, 122.9 };

/// Writes a simulated run as a RotorTwin vector table (rotortwin-cli vectors' layout).
void writeRun(const model::Rotor& rotor, const sb::BalancingRun& run, const QString& path)
{
  io::VectorTable t;
  t.keyphasor = "simulated";
  const auto ch = test::simulatedChannels(rotor);
  for (std::size_t i = 0; i < ch.size(); ++i)
  {
    io::MeasuredVector v;
    v.row = t.rowRuns.size();
    v.speedRpm = ch[i].speedRpm;
    v.probe = ch[i].probe;
    v.phasorM = run.repeatsM[i].front();
    t.rowRuns.push_back(run.name);
    t.rowAttributes.push_back({});
    t.vectors.push_back(v);
  }
  io::writeVectorTable(t, path.toStdString());
}

double norm1X(const sb::BalancingRun& run)
{
  double s = 0.0;
  for (std::size_t i = 0; i < run.repeatsM.size(); ++i)
    s += std::norm(run.meanM(i));
  return std::sqrt(s);
}

void typeInto(QLineEdit* edit, const QString& text)
{
  edit->setFocus();
  edit->selectAll();
  QTest::keyClick(edit, Qt::Key_Delete);
  QTest::keyClicks(edit, text);
}

void typeInto(QDoubleSpinBox* spin, double value)
{
  spin->setFocus();
  spin->selectAll();
  QTest::keyClicks(spin, QString::number(value));
  QTest::keyClick(spin, Qt::Key_Tab);
}
} // namespace

class BalancingPanelGuiTest : public QObject
{
  Q_OBJECT

  model::Rotor m_rotor;
  std::unique_ptr<QWidget> m_window;
  ProjectDocument* m_document = nullptr;
  BalancingPanel* m_panel = nullptr;
  QTemporaryDir m_dir;
  Eigen::VectorXcd m_unknown = Eigen::VectorXcd(2);

private Q_SLOTS:
  void initTestCase()
  {
    QVERIFY(m_dir.isValid());
    m_rotor = model::readModelFile(kModel.toStdString());
    m_unknown << sb::polarVector(36e-6, 50.0), sb::polarVector(21e-6, -140.0);
    const std::vector<sb::TrialWeight> trials = { { 0, 0.8e-3, 0.030, 45.0 },
                                                  { 1, 0.8e-3, 0.030, -90.0 } };
    const auto added = sb::addedPerRun(trials, 2);
    const char* names[] = { "reference.csv", "trial1.csv", "trial2.csv" };
    for (int k = 0; k < 3; ++k)
      writeRun(m_rotor,
               test::simulateRun(
                 m_rotor, kFrame, m_unknown + added[static_cast<std::size_t>(k)], names[k]),
               m_dir.filePath(QString::fromLatin1(names[k])));

    m_window = std::make_unique<QWidget>();
    m_document = new ProjectDocument(m_window.get());
    m_document->resetToModel(m_rotor, kModel);
    auto* scroll = new QScrollArea(m_window.get());
    m_panel = new BalancingPanel(m_document);
    scroll->setWidget(m_panel);
    scroll->setWidgetResizable(true);
    auto* layout = new QVBoxLayout(m_window.get());
    layout->addWidget(scroll);
    m_window->resize(1400, 950);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get(), rotortwin::test::kWindowWaitMs));
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get(), rotortwin::test::kWindowWaitMs));
  }

  void twoPlaneBalancingThroughThePanel()
  {
    // Method: trial runs (the combo's first entry), chosen with the keyboard.
    m_panel->methodCombo()->setFocus();
    QTest::keyClick(m_panel->methodCombo(), Qt::Key_Home);
    QCOMPARE(m_panel->methodCombo()->currentData().toString(), QStringLiteral("icm"));
    typeInto(m_panel->pathEdit(0), m_dir.filePath("reference.csv"));
    typeInto(m_panel->pathEdit(1), m_dir.filePath("trial1.csv"));
    typeInto(m_panel->pathEdit(2), m_dir.filePath("trial2.csv"));
    typeInto(m_panel->trialMassSpin(0), 0.8);
    typeInto(m_panel->trialAngleSpin(0), 45.0);
    typeInto(m_panel->trialMassSpin(1), 0.8);
    typeInto(m_panel->trialAngleSpin(1), -90.0);
    QCOMPARE(m_panel->trialAngleSpin(1)->value(), -90.0);
    QVERIFY(m_panel->fitFrameCheck()->isChecked());

    QTest::mouseClick(m_panel->computeButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!m_panel->isRunning() && m_panel->computeButton()->isEnabled(), 60000);
    QVERIFY2(m_panel->lastOutcome() && m_panel->lastOutcome()->error.isEmpty(),
             qPrintable(m_panel->messageLabel()->text()));
    const auto& o = *m_panel->lastOutcome();
    // The frame fitted from the trials is the one the runs were made in.
    QVERIFY(o.frame.sense == sb::AngleSense::AgainstRotation);
    QVERIFY2(std::abs(sb::wrapDeg(o.frame.keyphasorOffsetDeg - 122.9)) < 2.0,
             qPrintable(QString::number(o.frame.keyphasorOffsetDeg)));
    QCOMPARE(m_panel->planeTable()->rowCount(), 2);
    QCOMPARE(m_panel->predictionTable()->rowCount(), 8);
    QCOMPARE(m_panel->channelTable()->rowCount(), 8);
    QVERIFY(m_panel->bookkeepingLabel()->text().contains(QStringLiteral("against the rotation")));
    QVERIFY(
      m_panel->bookkeepingLabel()->text().contains(QStringLiteral("taken off after its run")));
    QVERIFY(m_panel->gradeLabel()->text().contains(QStringLiteral("ISO 21940-11")));

    // Mount what the panel lists on the simulated rig: at least 95 % of the 1X goes (issue 12).
    Eigen::VectorXcd mounted(2);
    for (int d = 0; d < 2; ++d)
      mounted(d) = o.plan.corrections[static_cast<std::size_t>(d)].split.mountedKgM;
    const double before = norm1X(test::simulateRun(m_rotor, kFrame, m_unknown, "before"));
    const double after = norm1X(test::simulateRun(m_rotor, kFrame, m_unknown + mounted, "after"));
    qInfo("1X %.3f um -> %.3f um after the screws the panel lists (%.1f %% removed)",
          before * 1e6,
          after * 1e6,
          100.0 * (1.0 - after / before));
    QVERIFY2(after <= 0.05 * before, qPrintable(QString::number(after / before)));

    // Saved in the project.
    const QJsonObject saved = m_document->project().balancing;
    QVERIFY(saved.contains(QStringLiteral("result")));
    QCOMPARE(saved.value(QStringLiteral("result"))
               .toObject()
               .value(QStringLiteral("planes"))
               .toArray()
               .size(),
             2);
    QVERIFY(m_document->isModified());
    QVERIFY(balancingReportHtml(saved).contains(QStringLiteral("ISO 21940-11")));

    if (const QString dir = qEnvironmentVariable("ROTORTWIN_SCREENSHOT_DIR"); !dir.isEmpty())
    {
      QTest::qWait(200);
      m_window->grab().save(dir + QStringLiteral("/balancing-panel.png"));
    }

    // A fresh panel on the same project shows the same session.
    BalancingPanel other(m_document);
    other.restoreSession(saved);
    QCOMPARE(other.pathEdit(1)->text(), m_panel->pathEdit(1)->text());
    QCOMPARE(other.planeTable()->item(0, 1)->text(), m_panel->planeTable()->item(0, 1)->text());
    QCOMPARE(other.predictionTable()->item(3, 3)->text(),
             m_panel->predictionTable()->item(3, 3)->text());
  }

  void badScrewMassNamesTheRow()
  {
    auto* table = m_panel->screwTable();
    const int rows = table->rowCount();
    QTest::mouseClick(m_panel->addScrewButton(), Qt::LeftButton);
    QCOMPARE(table->rowCount(), rows + 1);
    // Type into the new cell as a person does: double-click, type, Enter.
    table->scrollToBottom();
    const QRect rect = table->visualItemRect(table->item(rows, 0));
    QTest::mouseClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, rect.center());
    QTest::mouseDClick(table->viewport(), Qt::LeftButton, Qt::NoModifier, rect.center());
    QTRY_VERIFY(qobject_cast<QLineEdit*>(QApplication::focusWidget()));
    QWidget* editor = QApplication::focusWidget();
    if (auto* line = qobject_cast<QLineEdit*>(editor))
      line->selectAll();
    QTest::keyClicks(editor, QStringLiteral("abc"));
    QTest::keyClick(editor, Qt::Key_Return);
    QTRY_COMPARE(table->item(rows, 0)->text(), QStringLiteral("abc"));
    QVERIFY(!m_panel->compute());
    QVERIFY2(m_panel->messageLabel()->text().contains(QStringLiteral("row %1").arg(rows + 1)) &&
               m_panel->messageLabel()->text().contains(QStringLiteral("abc")),
             qPrintable(m_panel->messageLabel()->text()));
    // The last result is still there (nothing the user had is lost).
    QCOMPARE(m_panel->planeTable()->rowCount(), 2);
    table->removeRow(rows);
  }

  void missingFileIsNamed()
  {
    const QString keep = m_panel->pathEdit(1)->text();
    typeInto(m_panel->pathEdit(1), m_dir.filePath("no-such-trial.csv"));
    QTest::mouseClick(m_panel->computeButton(), Qt::LeftButton);
    QTRY_VERIFY_WITH_TIMEOUT(!m_panel->isRunning() && m_panel->computeButton()->isEnabled(), 60000);
    QVERIFY2(m_panel->messageLabel()->text().contains(QStringLiteral("no-such-trial.csv")),
             qPrintable(m_panel->messageLabel()->text()));
    QCOMPARE(m_panel->planeTable()->rowCount(), 2); // the earlier result stays
    typeInto(m_panel->pathEdit(1), keep);
  }

  void cleanupTestCase()
  {
    m_document->markSaved();
    m_window.reset();
  }
};

int main(int argc, char** argv)
{
  rotortwin::workbench::prepareApplication();
  QApplication app(argc, argv);
  BalancingPanelGuiTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "BalancingPanelGuiTest.moc"
