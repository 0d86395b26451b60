#include "TestControl.h"

#include "workbench/MainWindow.h"
#include "workbench/ModelEditorPanel.h"
#include "workbench/RecoveryFiles.h"
#include "workbench/SimulationPanel.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSaveFile>
#include <QSocketNotifier>
#include <QSpinBox>
#include <QTabWidget>

#include <cstdio>
#include <unistd.h>

using rotortwin::workbench::MainWindow;

TestControl::TestControl(MainWindow* window)
  : m_window(window)
  , m_notifier(new QSocketNotifier(STDIN_FILENO, QSocketNotifier::Read))
{
  QObject::connect(m_notifier, &QSocketNotifier::activated, [this] { readInput(); });
}

TestControl::~TestControl()
{
  delete m_notifier;
}

void TestControl::readInput()
{
  char chunk[4096];
  const ssize_t n = ::read(STDIN_FILENO, chunk, sizeof chunk);
  if (n <= 0)
  {
    m_notifier->setEnabled(false); // the test closed its end
    return;
  }
  m_buffer.append(chunk, n);
  qsizetype end;
  while ((end = m_buffer.indexOf('\n')) >= 0)
  {
    const QByteArray line = m_buffer.left(end).trimmed();
    m_buffer.remove(0, end + 1);
    if (line.isEmpty())
      continue;
    const QByteArray reply = execute(line) + '\n';
    std::fwrite(reply.constData(), 1, static_cast<std::size_t>(reply.size()), stdout);
    std::fflush(stdout);
  }
}

QByteArray TestControl::execute(const QByteArray& line)
{
  const QString text = QString::fromUtf8(line);
  const QString command = text.section(QLatin1Char(' '), 0, 0);
  const QString rest = text.section(QLatin1Char(' '), 1);
  auto ok = [](const QString& value = {})
  { return value.isEmpty() ? QByteArray("ok") : "ok " + value.toUtf8(); };
  auto error = [](const QString& message) { return "error " + message.toUtf8(); };

  if (command == QLatin1String("trigger"))
  {
    auto* action = m_window->findChild<QAction*>(rest);
    if (!action)
      return error(QStringLiteral("no action ") + rest);
    if (!action->isEnabled())
      return error(QStringLiteral("disabled"));
    action->trigger();
    return ok();
  }
  if (command == QLatin1String("click"))
  {
    auto* button = m_window->findChild<QAbstractButton*>(rest);
    if (!button)
      return error(QStringLiteral("no button ") + rest);
    button->click();
    return ok();
  }
  if (command == QLatin1String("set"))
  {
    const QString name = rest.section(QLatin1Char(' '), 0, 0);
    const QString value = rest.section(QLatin1Char(' '), 1);
    QWidget* w = m_window->findChild<QWidget*>(name);
    if (auto* d = qobject_cast<QDoubleSpinBox*>(w))
      d->setValue(value.toDouble());
    else if (auto* i = qobject_cast<QSpinBox*>(w))
      i->setValue(value.toInt());
    else if (auto* c = qobject_cast<QComboBox*>(w))
    {
      int index = c->findData(value);
      if (index < 0)
        index = c->findText(value);
      if (index < 0)
        return error(QStringLiteral("no item ") + value);
      c->setCurrentIndex(index);
    }
    else if (auto* e = qobject_cast<QLineEdit*>(w))
    {
      e->setText(value);
      Q_EMIT e->editingFinished();
    }
    else
      return error(QStringLiteral("no field ") + name);
    return ok();
  }
  if (command == QLatin1String("cell"))
  {
    const QStringList p = rest.split(QLatin1Char(' '));
    if (p.size() != 4)
      return error(QStringLiteral("cell TAB ROW COL TEXT"));
    const bool accepted = m_window->modelEditor()->setCell(
      static_cast<rotortwin::workbench::ModelEditorPanel::Tab>(p[0].toInt()),
      p[1].toInt(),
      p[2].toInt(),
      p[3]);
    return accepted ? ok() : error(QStringLiteral("refused"));
  }
  if (command == QLatin1String("save"))
    return m_window->saveProject(rest, true) ? ok() : error(QStringLiteral("save failed"));
  if (command == QLatin1String("export-report"))
  {
    QString message;
    return m_window->exportReport(rest, &message) ? ok() : error(message);
  }
  if (command == QLatin1String("autosave"))
  {
    m_window->document()->writeRecovery();
    return ok();
  }
  if (command == QLatin1String("answer"))
  {
    for (QWidget* top : QApplication::topLevelWidgets())
      if (auto* box = qobject_cast<QMessageBox*>(top); box && box->isVisible())
        for (QAbstractButton* b : box->buttons())
          if (b->text().remove(QLatin1Char('&')) == rest)
          {
            b->click();
            return ok();
          }
    return error(QStringLiteral("no message box with ") + rest);
  }
  if (command == QLatin1String("dump"))
  {
    QSaveFile file(rest);
    const QByteArray bytes =
      rotortwin::workbench::writeProjectJson(m_window->document()->project());
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
      return error(file.errorString());
    return ok();
  }
  if (command == QLatin1String("get"))
  {
    if (rest == QLatin1String("started"))
      return ok(m_started ? QStringLiteral("1") : QStringLiteral("0"));
    if (rest == QLatin1String("modified"))
      return ok(m_window->document()->isModified() ? QStringLiteral("1") : QStringLiteral("0"));
    if (rest == QLatin1String("title"))
      return ok(m_window->windowTitle().replace(
        QStringLiteral("[*]"), m_window->isWindowModified() ? QStringLiteral("*") : QString()));
    if (rest == QLatin1String("status"))
      return ok(m_window->simulationPanel()->statusText());
    if (rest == QLatin1String("running"))
      return ok(m_window->simulationPanel()->isRunning() ? QStringLiteral("1")
                                                         : QStringLiteral("0"));
    if (rest == QLatin1String("tab"))
      return ok(QString::number(m_window->viewTabs()->currentIndex()));
    if (rest == QLatin1String("active-log"))
      return ok(m_window->activeLogName());
    if (rest == QLatin1String("recovery-folder"))
      return ok(rotortwin::workbench::RecoveryFiles::folder());
    return error(QStringLiteral("unknown ") + rest);
  }
  if (command == QLatin1String("quit"))
  {
    m_window->close();
    return ok();
  }
  return error(QStringLiteral("unknown command ") + command);
}
