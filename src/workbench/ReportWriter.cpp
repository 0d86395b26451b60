#include "workbench/ReportWriter.h"

#include "workbench/BalancingPanel.h"

#include "signal/IsoZones.h"
#include "signal/OverallValues.h"
#include "views/ChartViewBase.h"
#include "workbench/ProjectDocument.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextDocument>
#include <QUrl>
#include <QWidget>

#include <algorithm>

namespace rotortwin::workbench
{
namespace
{
QString esc(const QString& s)
{
  return s.toHtmlEscaped();
}
QString esc(const std::string& s)
{
  return QString::fromStdString(s).toHtmlEscaped();
}
QString num(double v, int precision = 4)
{
  return QString::number(v, 'g', precision);
}

QString table(const QStringList& headers, const QVector<QStringList>& rows)
{
  QString html = QStringLiteral("<table border='1' cellspacing='0' cellpadding='3'><tr>");
  for (const auto& h : headers)
    html += QStringLiteral("<th bgcolor='#dde4ee'>%1</th>").arg(esc(h));
  html += QStringLiteral("</tr>");
  for (const auto& r : rows)
  {
    html += QStringLiteral("<tr>");
    for (const auto& c : r)
      html += QStringLiteral("<td>%1</td>").arg(esc(c));
    html += QStringLiteral("</tr>");
  }
  return html + QStringLiteral("</table>");
}

QImage renderWidget(QWidget* w)
{
  // Render at a fixed size so reports look the same whatever the window size. A chart view
  // gives its charts only (not the source or station chooser above them), laid out for that
  // size: ticks, fonts and legend as they would be on a window of it.
  if (auto* chart = qobject_cast<views::ChartViewBase*>(w))
    return chart->renderChartsImage(QSize(900, 300 + 160 * std::max(1, chart->paneCount())), 2.0);
  const QSize old = w->size();
  const bool wasHidden = !w->isVisible();
  if (wasHidden || old.width() < 600)
    w->resize(900, 420);
  QImage image = w->grab().toImage();
  if (wasHidden || old.width() < 600)
    w->resize(old);
  return image;
}
} // namespace

QString reportHtml(const ReportInput& in, const QString& imagePrefix)
{
  const model::Rotor& r = in.project->rotor;
  QString h;
  h += QStringLiteral("<html><head><meta charset='utf-8'><title>RotorTwin report</title></head>"
                      "<body style='font-family: sans-serif'>");
  h += QStringLiteral("<h1>RotorTwin report: %1</h1>").arg(esc(r.name));
  h += QStringLiteral("<p>Created %1. Model source: %2.</p>")
         .arg(QDateTime::currentDateTime().toString(Qt::ISODate), esc(in.project->modelSourcePath));

  h += QStringLiteral("<h2>Model parameters</h2><h3>Shaft sections</h3>");
  QVector<QStringList> rows;
  for (const auto& s : r.sections)
    rows.append({ num(s.lengthM),
                  num(s.outerDiameterStartM),
                  num(s.outerDiameterEndM),
                  num(s.innerDiameterStartM),
                  QString::fromStdString(s.material) });
  h += table({ QStringLiteral("L [m]"),
               QStringLiteral("Do start [m]"),
               QStringLiteral("Do end [m]"),
               QStringLiteral("Di [m]"),
               QStringLiteral("Material") },
             rows);
  rows.clear();
  for (const auto& d : r.disks)
    rows.append({ QString::fromStdString(d.name),
                  num(d.positionM),
                  num(d.massKg),
                  num(d.polarInertiaKgM2),
                  num(d.diametralInertiaKgM2) });
  h += QStringLiteral("<h3>Disks</h3>") + table({ QStringLiteral("Name"),
                                                  QStringLiteral("z [m]"),
                                                  QStringLiteral("m [kg]"),
                                                  QStringLiteral("Ip [kg m²]"),
                                                  QStringLiteral("Id [kg m²]") },
                                                rows);
  rows.clear();
  for (const auto& b : r.bearings)
  {
    const auto c = b.coefficients.empty() ? model::BearingCoefficients{} : b.coefficients[0];
    rows.append({ QString::fromStdString(b.name),
                  num(b.positionM),
                  num(c.kxxNPerM),
                  num(c.kyyNPerM),
                  num(c.kxyNPerM),
                  num(c.cxxNsPerM),
                  num(c.cyyNsPerM),
                  num(c.kRotXNmPerRad),
                  num(c.kRotYNmPerRad),
                  b.speedsRpm.empty() ? QStringLiteral("constant")
                                      : QStringLiteral("%1 speeds").arg(b.speedsRpm.size()) });
  }
  h += QStringLiteral("<h3>Bearings</h3>") + table({ QStringLiteral("Name"),
                                                     QStringLiteral("z [m]"),
                                                     QStringLiteral("kxx [N/m]"),
                                                     QStringLiteral("kyy [N/m]"),
                                                     QStringLiteral("kxy [N/m]"),
                                                     QStringLiteral("cxx [N s/m]"),
                                                     QStringLiteral("cyy [N s/m]"),
                                                     QStringLiteral("kθx [N m/rad]"),
                                                     QStringLiteral("kθy [N m/rad]"),
                                                     QStringLiteral("Table") },
                                                   rows);
  rows.clear();
  for (const auto& p : r.probes)
    rows.append({ QString::fromStdString(p.name), num(p.positionM), num(p.angleDeg) });
  h +=
    QStringLiteral("<h3>Probes</h3>") +
    table({ QStringLiteral("Name"), QStringLiteral("z [m]"), QStringLiteral("Angle [°]") }, rows);
  rows.clear();
  for (const auto& u : r.unbalances)
    rows.append(
      { QString::fromStdString(u.name), num(u.positionM), num(u.magnitudeKgM), num(u.phaseDeg) });
  h += QStringLiteral("<h3>Unbalances</h3>") + table({ QStringLiteral("Name"),
                                                       QStringLiteral("z [m]"),
                                                       QStringLiteral("m e [kg m]"),
                                                       QStringLiteral("Phase [°]") },
                                                     rows);

  h += QStringLiteral("<h2>Identified modes</h2>");
  rows.clear();
  for (const auto& m : in.project->modes)
    rows.append({ m.logName,
                  m.channelName,
                  num(m.naturalFrequencyHz, 5),
                  num(m.dampingRatio, 4),
                  num(m.massKg),
                  num(m.stiffnessNPerM),
                  num(m.dampingNsPerM) });
  h += rows.isEmpty() ? QStringLiteral("<p>No modes identified yet.</p>")
                      : table({ QStringLiteral("Log"),
                                QStringLiteral("Channel"),
                                QStringLiteral("fn [Hz]"),
                                QStringLiteral("ζ"),
                                QStringLiteral("m [kg]"),
                                QStringLiteral("k [N/m]"),
                                QStringLiteral("c [N s/m]") },
                              rows);

  h += QStringLiteral("<h2>Model against measurement</h2>");
  if (in.comparison.isEmpty())
    h += QStringLiteral("<p>No measured 1x vectors to compare (a log with a keyphasor and "
                        "probe channels is needed).</p>");
  else
  {
    h += QStringLiteral("<p>Log %1 at %2 rpm. Error = (X_model - X_meas)/X_meas; "
                        "χ = X_true/X_model.</p>")
           .arg(esc(in.comparisonLog))
           .arg(in.comparisonSpeedRpm, 0, 'f', 0);
    rows.clear();
    for (const auto& c : in.comparison)
      rows.append({ c.probe,
                    num(c.measuredM * 1e6),
                    num(c.modelM * 1e6),
                    QString::number(c.errorPercent, 'f', 1),
                    QString::number(c.chi, 'f', 3),
                    QString::number(c.measuredPhaseDeg, 'f', 0),
                    QString::number(c.modelPhaseDeg, 'f', 0) });
    h += table({ QStringLiteral("Probe"),
                 QStringLiteral("Measured [µm pk]"),
                 QStringLiteral("Model [µm pk]"),
                 QStringLiteral("Error [%]"),
                 QStringLiteral("χ"),
                 QStringLiteral("Measured lag [°]"),
                 QStringLiteral("Model lag [°]") },
               rows);
  }

  h += balancingReportHtml(in.project->balancing);
  h += QStringLiteral("<h2>Vibration severity (ISO 10816-1, class I)</h2>");
  rows.clear();
  if (in.log && in.log->log)
  {
    const auto bounds = signal::iso10816Boundaries(signal::MachineClass::I);
    for (const auto& c : in.log->log->channels)
    {
      if (!signal::quantityOfUnit(c.unit))
        continue;
      try
      {
        const double v = signal::rmsVelocityMmPerS(c.samples, c.sampleRateHz, c.unit);
        rows.append({ QString::fromStdString(c.name),
                      QString::number(v, 'f', 3),
                      QString::fromStdString(signal::toString(signal::classifyZone(v, bounds))) });
      }
      catch (const std::exception& e)
      {
        // The channel stays in the table with the reason, so the report never looks complete
        // where it is not.
        rows.append({ QString::fromStdString(c.name),
                      QStringLiteral("–"),
                      QStringLiteral("not computed: ") + QString::fromStdString(e.what()) });
      }
    }
  }
  h +=
    rows.isEmpty()
      ? QStringLiteral("<p>No measured channel in a displacement, velocity or acceleration "
                       "unit.</p>")
      : QStringLiteral("<p>Boundaries A/B 0.71, B/C 1.8, C/D 4.5 mm/s RMS, 10-1000 Hz. "
                       "ISO 10816-1 is withdrawn (replaced by ISO 20816-1); the thesis used "
                       "it.</p>") +
          table(
            { QStringLiteral("Channel"), QStringLiteral("v RMS [mm/s]"), QStringLiteral("Zone") },
            rows);

  h += QStringLiteral("<h2>Plots</h2>");
  for (int i = 0; i < in.charts.size(); ++i)
    h += QStringLiteral("<h3>%1</h3><p><img src='%2%3.png' width='640'></p>")
           .arg(esc(in.charts[i].first), imagePrefix)
           .arg(i);
  h += QStringLiteral("</body></html>");
  return h;
}

bool writeReport(const ReportInput& input, const QString& path, QString* error)
{
  QVector<QImage> images;
  for (const auto& c : input.charts)
    images.append(renderWidget(c.second));
  const QFileInfo info(path);
  if (path.endsWith(QLatin1String(".pdf"), Qt::CaseInsensitive))
  {
    QTextDocument doc;
    for (int i = 0; i < images.size(); ++i)
      doc.addResource(
        QTextDocument::ImageResource, QUrl(QStringLiteral("plot%1.png").arg(i)), images[i]);
    doc.setHtml(reportHtml(input, QStringLiteral("plot")));
    // Through a temporary file renamed on commit: a failed or killed export leaves the previous
    // report whole.
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
    {
      if (error)
        *error = QObject::tr("%1: cannot write: %2").arg(path, file.errorString());
      return false;
    }
    {
      QPdfWriter writer(&file);
      writer.setPageSize(QPageSize(QPageSize::A4));
      writer.setResolution(150);
      writer.setTitle(QStringLiteral("RotorTwin report"));
      writer.setCreator(QStringLiteral("RotorTwin"));
      doc.setPageSize(QSizeF(writer.width(), writer.height()));
      doc.print(&writer);
    }
    if (file.size() == 0 || !file.commit())
    {
      file.cancelWriting();
      if (error)
        *error = QObject::tr("%1: the PDF could not be written").arg(path);
      return false;
    }
    return true;
  }
  const QString dirName = info.completeBaseName() + QStringLiteral("_files");
  QDir(info.absolutePath()).mkpath(dirName);
  for (int i = 0; i < images.size(); ++i)
  {
    QSaveFile image(
      QDir(info.absolutePath()).filePath(dirName + QStringLiteral("/plot%1.png").arg(i)));
    if (!image.open(QIODevice::WriteOnly) || !images[i].save(&image, "PNG") || !image.commit())
    {
      if (error)
        *error = QObject::tr("%1: cannot write: %2").arg(image.fileName(), image.errorString());
      return false;
    }
  }
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
  {
    if (error)
      *error = QObject::tr("%1: cannot write: %2").arg(path, file.errorString());
    return false;
  }
  file.write(reportHtml(input, dirName + QStringLiteral("/plot")).toUtf8());
  if (!file.commit())
  {
    if (error)
      *error = QObject::tr("%1: cannot write: %2").arg(path, file.errorString());
    return false;
  }
  return true;
}

} // namespace rotortwin::workbench
