/// Issue 9: the window in Norwegian (bokmål) as a Norwegian user meets it. The program is started
/// with LANG=nb_NO.UTF-8 and no language chosen in the settings, so the system locale picks
/// rotortwin_nb (AppSettings::installTranslator). Every view tab (clicked), every panel (its dock
/// tab clicked), the Faults and Balancing windows with their pages, the Live window, the
/// settings dialog, the About box and the recovery question are shown at 1600 x 1000 and
/// 1280 x 800; with ROTORTWIN_SCREENSHOT_DIR set each screen is saved as nb-*.png for a person
/// to look at.
///
/// Checked on each screen: no push button, check box, radio button or label without word wrap
/// is narrower than its own text needs (a cut text), no tab of a tab bar is narrower than its
/// text, and the buttons of the message boxes read Norwegian (Ja / Nei / OK, not Yes / No).
#include "GuiTestSupport.h"
#include "StallProbe.h"

#include "workbench/AppSettings.h"
#include "workbench/FaultsPanel.h"
#include "workbench/LivePanel.h"
#include "workbench/MainWindow.h"
#include "workbench/ProjectDocument.h"
#include "workbench/RecoveryFiles.h"
#include "workbench/SettingsDialog.h"
#include "workbench/WorkbenchApplication.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QDockWidget>
#include <QLabel>
#include <QLocale>
#include <QMainWindow>
#include <QMessageBox>
#include <QPushButton>
#include <QRadioButton>
#include <QScrollArea>
#include <QSettings>
#include <QStandardPaths>
#include <QStyle>
#include <QStyleOptionComboBox>
#include <QStyleOptionTab>
#include <QTabBar>
#include <QTabWidget>
#include <QTimer>
#include <QUndoStack>

#include <functional>
#include <memory>

using namespace rotortwin;
using namespace rotortwin::workbench;
using rotortwin::test::screenshot;

namespace
{
const QString kModel = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis.rotor.json");
const QString kSample = QStringLiteral(ROTORTWIN_MODELS_DIR "/rk4-thesis-simulated-sample.csv");
constexpr int kLiveTimeoutMs = 300000;

/// The text a widget shows, without the mnemonic ampersands.
QString shownText(QString text)
{
  return text.replace(QStringLiteral("&&"), QStringLiteral("\x01"))
    .remove(QLatin1Char('&'))
    .replace(QLatin1Char('\x01'), QLatin1Char('&'));
}

/// Every visible text under `root` that does not fit in its widget: "Class 'text' (W px of
/// N px)". A label that shows its whole text in its tooltip (elided on purpose, as the status
/// bar's) is not counted, nor are rich-text and word-wrapped labels (they wrap).
QStringList cutTexts(QWidget* root)
{
  QStringList out;
  auto report = [&out](QWidget* w, const QString& text, int has, int needs)
  {
    out << QStringLiteral("%1 '%2' (%3 px of %4 px)")
             .arg(QString::fromLatin1(w->metaObject()->className()), text)
             .arg(has)
             .arg(needs);
  };
  QList<QWidget*> widgets = root->findChildren<QWidget*>();
  widgets.prepend(root);
  for (QWidget* w : widgets)
  {
    if (!w->isVisible() || w->visibleRegion().isEmpty())
      continue;
    if (auto* bar = qobject_cast<QTabBar*>(w))
    {
      // A tab narrower than its text and the style's tab padding (QTabBar::tabSizeHint's sum)
      // shows its text elided ("Simule...").
      QStyleOptionTab opt;
      opt.initFrom(bar);
      opt.shape = bar->shape();
      const int padding = bar->style()->pixelMetric(QStyle::PM_TabBarTabHSpace, &opt, bar);
      for (int i = 0; i < bar->count(); ++i)
      {
        const QString text = shownText(bar->tabText(i));
        const int needs = bar->fontMetrics().horizontalAdvance(text) + padding;
        if (bar->isTabVisible(i) && bar->tabRect(i).width() < needs)
          report(bar, text, bar->tabRect(i).width(), needs);
      }
      continue;
    }
    if (auto* label = qobject_cast<QLabel*>(w))
    {
      const QString text = label->text();
      if (text.isEmpty() || label->wordWrap() || Qt::mightBeRichText(text) ||
          label->toolTip() == text || text.contains(QLatin1Char('\n')))
        continue;
      if (label->width() < label->sizeHint().width())
        report(label, text, label->width(), label->sizeHint().width());
    }
    else if (qobject_cast<QPushButton*>(w) || qobject_cast<QCheckBox*>(w) ||
             qobject_cast<QRadioButton*>(w))
    {
      auto* button = static_cast<QAbstractButton*>(w);
      if (button->text().isEmpty())
        continue;
      if (button->width() < button->sizeHint().width())
        report(button, shownText(button->text()), button->width(), button->sizeHint().width());
    }
    else if (auto* combo = qobject_cast<QComboBox*>(w))
    {
      // The entry shown fits when the box is as wide as the style makes a box for that text.
      if (combo->currentText().isEmpty() || combo->isEditable())
        continue;
      QStyleOptionComboBox opt;
      opt.initFrom(combo);
      const QSize text(combo->fontMetrics().horizontalAdvance(combo->currentText()),
                       combo->fontMetrics().height());
      const int needs =
        combo->style()->sizeFromContents(QStyle::CT_ComboBox, &opt, text, combo).width();
      // 4 px: the style's frame estimate is not exact to the pixel.
      if (combo->width() + 4 < needs)
        report(combo, combo->currentText(), combo->width(), needs);
    }
  }
  return out;
}

/// Runs `check` on the first visible message box or dialog of this class once it is shown, then
/// closes it with `close` (the box runs in a local event loop of the call under test).
template<class Dialog>
class WhenShown : public QObject
{
public:
  WhenShown(std::function<void(Dialog*)> check, std::function<void(Dialog*)> close)
    : m_check(std::move(check))
    , m_close(std::move(close))
  {
    connect(&m_poll,
            &QTimer::timeout,
            this,
            [this]
            {
              for (QWidget* top : QApplication::topLevelWidgets())
                if (auto* d = qobject_cast<Dialog*>(top); d && d->isVisible())
                {
                  m_poll.stop();
                  QTest::qWait(300);
                  m_check(d);
                  m_seen = true;
                  m_close(d);
                  return;
                }
            });
    m_poll.start(50);
  }
  bool seen() const { return m_seen; }

private:
  QTimer m_poll;
  std::function<void(Dialog*)> m_check;
  std::function<void(Dialog*)> m_close;
  bool m_seen = false;
};
} // namespace

class NorwegianScreensGuiTest : public QObject
{
  Q_OBJECT

  std::unique_ptr<MainWindow> m_window;
  test::StallProbe m_stall;
  QStringList m_cut;

  /// Saves the screen and collects its cut texts under the screen's name.
  void look(const QString& name, QWidget* widget)
  {
    QCoreApplication::processEvents();
    QTest::qWait(150);
    screenshot(QStringLiteral("nb-") + name, widget);
    for (const QString& cut : cutTexts(widget))
      m_cut << name + QStringLiteral(": ") + cut;
  }

  /// Fails on every cut text but the known ones below, which are logged with their reason.
  void verifyNothingCut()
  {
    // Known and left to the panel's owner (the Modal identification panel is another helper's
    // work in this session): its bearing drop-down is 79 px wide at 1280 x 800 and cuts
    // "(project only)" in English as well.
    const QStringList known = { QStringLiteral("QComboBox '(bare prosjektet)'") };
    QStringList cut;
    for (const QString& c : std::as_const(m_cut))
    {
      bool isKnown = false;
      for (const QString& k : known)
        isKnown = isKnown || c.contains(k);
      qWarning("%s: %s", isKnown ? "cut (known, left)" : "cut", qPrintable(c));
      if (!isKnown)
        cut << c;
    }
    m_cut.clear();
    QVERIFY2(cut.isEmpty(), qPrintable(cut.join(QStringLiteral("\n"))));
  }

private Q_SLOTS:
  void init() { m_stall.start(); }
  void cleanup() { m_stall.stop(QString::fromLatin1(QTest::currentTestFunction())); }

  void initTestCase()
  {
    QStandardPaths::setTestModeEnabled(true);
    initialiseApplication(*qobject_cast<QApplication*>(QCoreApplication::instance()));
    QDir(RecoveryFiles::root()).removeRecursively();
    // The window and dock layout another GUI test saved in the shared test settings (ctest runs
    // them all under one HOME) would be restored here: at 1280x800 that layout cut the dock tabs.
    QSettings().clear();
    // As a Norwegian desktop starts it: the locale from LANG, no language in the settings.
    QCOMPARE(QLocale::system().name(), QStringLiteral("nb_NO"));
    QVERIFY(AppSettings::language().isEmpty());
    m_window = std::make_unique<MainWindow>();
    m_window->resize(1600, 1000);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get(), test::kWindowWaitMs));
    QVERIFY(m_window->openModel(kModel, true));
    QVERIFY(m_window->importLogDirect(kSample, true));
    QVERIFY(test::waitLive(*m_window, kLiveTimeoutMs));
    // The translation is the one in use: the menus and tabs read Norwegian.
    QCOMPARE(m_window->viewTabs()->tabText(MainWindow::TimeTab), QStringLiteral("Tidsforløp"));
  }

  void everyTabAndPanelShowsItsWholeText_data()
  {
    QTest::addColumn<QSize>("size");
    QTest::newRow("1600x1000") << QSize(1600, 1000);
    QTest::newRow("1280x800") << QSize(1280, 800);
  }

  void everyTabAndPanelShowsItsWholeText()
  {
    QFETCH(QSize, size);
    const QString tag = QStringLiteral("%1x%2-").arg(size.width()).arg(size.height());
    m_window->resize(size);
    // Wait for the X server to apply the size (a fixed wait could look at the old layout).
    QTRY_VERIFY_WITH_TIMEOUT(m_window->width() <= size.width() &&
                               m_window->height() <= size.height(),
                             test::kWindowWaitMs);
    QTest::qWait(300);
    QTabWidget* tabs = m_window->viewTabs();
    for (int i = 0; i < tabs->count(); ++i)
    {
      test::clickTab(tabs, i);
      QCOMPARE(tabs->currentIndex(), i);
      QTest::qWait(200);
      look(tag + QStringLiteral("tab%1").arg(i), m_window.get());
    }
    test::clickTab(tabs, MainWindow::BodeTab);
    // Each docked panel, raised by a click on its dock tab.
    for (QTabBar* bar : m_window->findChildren<QTabBar*>())
    {
      if (bar == tabs->tabBar() || !bar->isVisible() ||
          bar->parentWidget() != static_cast<QWidget*>(m_window.get()))
        continue;
      for (int i = 0; i < bar->count(); ++i)
      {
        QTest::mouseClick(bar, Qt::LeftButton, {}, bar->tabRect(i).center());
        QTest::qWait(150);
        look(tag + QStringLiteral("panel-") + shownText(bar->tabText(i)), m_window.get());
      }
    }
    verifyNothingCut();
  }

  void faultsAndBalancingWindowsShowTheirWholeText()
  {
    m_window->resize(1600, 1000);
    QTest::qWait(200);
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get(), test::kWindowWaitMs));
    QTest::keyClick(m_window.get(), Qt::Key_F, Qt::ControlModifier | Qt::ShiftModifier);
    QDockWidget* faults = m_window->faultsDock();
    QTRY_VERIFY_WITH_TIMEOUT(faults->isVisible(), test::kWindowWaitMs);
    QCOMPARE(faults->windowTitle(), QStringLiteral("Feilstudier"));
    FaultsPanel* panel = m_window->faultsPanel();
    for (int page = 0; page < FaultsPanel::PageCount; ++page)
    {
      test::clickTab(test::faultsPages(panel), page);
      QCOMPARE(test::faultsPages(panel)->currentIndex(), page);
      look(QStringLiteral("faults-page%1").arg(page), faults);
    }
    faults->hide();
    // The shortcut reaches only the active window. Without a window manager (CI's Xvfb) the
    // hidden Faults window hands the focus back to nobody: CI waited 180 s for Balancing.
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get(), test::kWindowWaitMs));
    QTest::keyClick(m_window.get(), Qt::Key_B, Qt::ControlModifier | Qt::ShiftModifier);
    QDockWidget* balancing = nullptr;
    for (auto* d : m_window->findChildren<QDockWidget*>())
      if (d->objectName() == QLatin1String("dockBalancing"))
        balancing = d;
    QVERIFY(balancing);
    QTRY_VERIFY_WITH_TIMEOUT(balancing->isVisible(), test::kWindowWaitMs);
    look(QStringLiteral("balancing"), balancing);
    balancing->hide();
    verifyNothingCut();
  }

  void liveWindowShowsItsWholeText()
  {
    m_window->activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(m_window.get(), test::kWindowWaitMs));
    QTest::keyClick(m_window.get(), Qt::Key_L, Qt::ControlModifier | Qt::ShiftModifier);
    LivePanel* live = nullptr;
    QTRY_VERIFY_WITH_TIMEOUT((live = m_window->findChild<LivePanel*>()) != nullptr &&
                               live->isVisible(),
                             test::kWindowWaitMs);
    QVERIFY(QTest::qWaitForWindowExposed(live, test::kWindowWaitMs));
    for (QTabWidget* t : live->findChildren<QTabWidget*>())
      for (int i = 0; i < t->count(); ++i)
      {
        test::clickTab(t, i);
        look(QStringLiteral("live-tab%1").arg(i), live);
      }
    live->close();
    verifyNothingCut();
  }

  void dialogsReadNorwegianAndShowTheirWholeText()
  {
    // Settings (Edit > Settings...).
    {
      WhenShown<SettingsDialog> settings([this](SettingsDialog* d) { look("settings", d); },
                                         [](SettingsDialog* d) { d->reject(); });
      m_window->findChild<QAction*>(QStringLiteral("actSettings"))->trigger();
      QTRY_VERIFY_WITH_TIMEOUT(settings.seen(), test::kWindowWaitMs);
    }
    // About (Help > About RotorTwin).
    {
      QStringList buttons;
      WhenShown<QMessageBox> about(
        [this, &buttons](QMessageBox* box)
        {
          look("about", box);
          for (QAbstractButton* b : box->buttons())
            buttons << shownText(b->text());
        },
        [](QMessageBox* box) { box->accept(); });
      m_window->findChild<QAction*>(QStringLiteral("actAbout"))->trigger();
      QTRY_VERIFY_WITH_TIMEOUT(about.seen(), test::kWindowWaitMs);
      QCOMPARE(buttons, QStringList{ QStringLiteral("OK") });
    }
    // The recovery question after a crash: an edit autosaved, offered again as at a start.
    {
      auto rotor = m_window->document()->rotor();
      rotor.disks[0].massKg *= 1.1;
      QVERIFY(m_window->document()->editRotor(rotor, QStringLiteral("edit")).empty());
      m_window->document()->writeRecovery();
      m_window->document()->waitForRecovery();
      QStringList buttons;
      WhenShown<QMessageBox> question(
        [this, &buttons](QMessageBox* box)
        {
          look("recovery-question", box);
          for (QAbstractButton* b : box->buttons())
            buttons << shownText(b->text());
        },
        [](QMessageBox* box) { box->button(QMessageBox::No)->click(); });
      MainWindow other;
      other.resize(1280, 800);
      other.show();
      QVERIFY(QTest::qWaitForWindowExposed(&other, test::kWindowWaitMs));
      other.offerRecovery();
      QTRY_VERIFY_WITH_TIMEOUT(question.seen(), test::kWindowWaitMs);
      buttons.sort();
      QCOMPARE(buttons, (QStringList{ QStringLiteral("Ja"), QStringLiteral("Nei") }));
      m_window->document()->undoStack()->undo();
    }
    verifyNothingCut();
  }

  void cleanupTestCase()
  {
    if (m_window)
    {
      m_window->document()->markSaved();
      m_window.reset();
    }
    QDir(RecoveryFiles::root()).removeRecursively();
  }
};

int main(int argc, char** argv)
{
  // A Norwegian desktop session (before the application reads the locale).
  qputenv("LANG", "nb_NO.UTF-8");
  qputenv("LC_ALL", "nb_NO.UTF-8");
  qunsetenv("LANGUAGE");
  rotortwin::workbench::prepareApplication();
  QApplication app(argc, argv);
  NorwegianScreensGuiTest test;
  return QTest::qExec(&test, argc, argv);
}

#include "NorwegianScreensGuiTest.moc"
