#include "report/progress_pdf.hpp"

#include <QBuffer>
#include <QChart>
#include <QChartView>
#include <QCoreApplication>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QTextDocument>
#include <QUrl>
#include <cmath>

#include "report/export_file.hpp"
#include "report/report_text.hpp"
#include "report/trend_chart.hpp"
#include "text/event_text.hpp"
#include "text/joint_text.hpp"

namespace ulel::app::report {
namespace {

QString pdfText(const char* source) { return QCoreApplication::translate("ProgressPdf", source); }
QString esc(const std::string& s) { return QString::fromStdString(s).toHtmlEscaped(); }

// Chart size in the document's layout units (1/96 in), and the raster's oversampling (~290 dpi).
constexpr int kChartWidth = 318;
constexpr int kChartHeight = 210;
constexpr int kChartScale = 3;

QString sexText(database::Sex s) {
  switch (s) {
    case database::Sex::Female:
      return pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "female"));
    case database::Sex::Male:
      return pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "male"));
    case database::Sex::Other:
      return pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "other"));
    case database::Sex::Unspecified:
      break;
  }
  return QStringLiteral("—");
}

QString sideText(database::AffectedSide s) {
  switch (s) {
    case database::AffectedSide::Left:
      return pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "left"));
    case database::AffectedSide::Right:
      return pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "right"));
    case database::AffectedSide::Both:
      return pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "both"));
    case database::AffectedSide::None:
      break;
  }
  return QStringLiteral("—");
}

QString sensitivityText(session::SpasmSensitivity s) {
  switch (s) {
    case session::SpasmSensitivity::Low:
      return pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "low"));
    case session::SpasmSensitivity::Medium:
      return pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "medium"));
    case session::SpasmSensitivity::High:
      return pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "high"));
  }
  return {};
}

QString row(const QString& label, const QString& value) {
  return QStringLiteral("<tr><td class='k'>%1</td><td>%2</td></tr>").arg(label.toHtmlEscaped(), value);
}

QString stationName() { return pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "ULEL therapy station")); }

/// The header's first line: the clinic's name, else the station's.
QString clinicName(const ReportData& d) { return d.clinic ? QString::fromStdString(d.clinic->name) : stationName(); }

/// A note's text as HTML: escaped, line breaks kept.
QString noteHtml(const std::string& text) {
  return QString::fromStdString(text).toHtmlEscaped().replace(QLatin1Char('\n'), QStringLiteral("<br/>"));
}

}  // namespace

ProgressPdfBuilder::ProgressPdfBuilder(ReportData data, QString author, QLocale locale)
    : data_(std::move(data)), author_(std::move(author)), locale_(std::move(locale)) {}

int ProgressPdfBuilder::stepCount() const noexcept { return static_cast<int>(kTrendMetrics.size()) + 1; }

void ProgressPdfBuilder::step() {
  if (done()) return;
  const auto index = static_cast<std::size_t>(steps_done_);
  if (index < kTrendMetrics.size())
    renderChart(index);
  else
    printDocument();
  ++steps_done_;
}

void ProgressPdfBuilder::buildAll() {
  while (!done()) step();
}

void ProgressPdfBuilder::renderChart(std::size_t index) {
  QChart* chart = buildTrendChart(data_.progress, kTrendMetrics[index], locale_, true);
  QChartView view(chart);  // owns the chart
  view.setRenderHint(QPainter::Antialiasing);
  view.setFrameShape(QFrame::NoFrame);
  view.resize(kChartWidth, kChartHeight);
  (void)view.grab();  // lays the chart out at this size
  QImage image(kChartWidth * kChartScale, kChartHeight * kChartScale, QImage::Format_RGB32);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    view.render(&painter, QRectF(0, 0, image.width(), image.height()), view.viewport()->rect());
  }
  charts_.push_back(std::move(image));
}

QString ProgressPdfBuilder::buildHtml() const {
  const auto& patient = data_.progress.patient;
  const auto& p = patient.data;
  const QLocale& l = locale_;
  QString h;
  h += QStringLiteral(
      "<html><head><style>"
      "body { font-size: 8.5pt; }"
      "h1 { font-size: 15pt; margin-bottom: 0; }"
      "h2 { font-size: 11pt; margin-top: 12pt; margin-bottom: 4pt; color: #1a3d6d; }"
      "p.sub { color: #444444; margin-top: 2pt; }"
      "table.grid { border-collapse: collapse; }"
      "table.grid th { background-color: #e3e9f2; font-weight: bold; }"
      "td.k { color: #444444; padding-right: 12px; }"
      "td.n { text-align: right; }"
      "td.s { background-color: #f2f5f9; }"
      "</style></head><body>");
  // Clinic header: the clinic as an admin set it (its contact line below), then the report's origin.
  h += QStringLiteral("<h1>%1</h1>").arg(clinicName(data_).toHtmlEscaped());
  if (data_.clinic && !data_.clinic->contact.empty())
    h += QStringLiteral("<p class='sub'>%1</p>").arg(esc(data_.clinic->contact));
  const QString title = pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Progress report"));
  h += QStringLiteral("<p class='sub'>%1<br/>%2</p>")
           .arg((data_.clinic ? pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "%1 · %2")).arg(title, stationName()) : title)
                    .toHtmlEscaped(),
                pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Database: %1 · generated %2 by %3"))
                    .arg(data_.database_path, formatDateTime(data_.generated_at, l), author_)
                    .toHtmlEscaped());

  // The patient.
  h += QStringLiteral("<h2>%1</h2>").arg(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Patient")).toHtmlEscaped());
  h += QStringLiteral("<table cellspacing='0' cellpadding='1'>");
  h += row(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Name")), QStringLiteral("<b>%1</b>").arg(esc(p.name)));
  h += row(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Identifier")), esc(p.identifier));
  QString birth = QStringLiteral("—");
  if (p.birth_date) {
    const QDate d = QDate::fromString(QString::fromStdString(*p.birth_date), Qt::ISODate);
    birth = d.isValid() ? l.toString(d, QLocale::ShortFormat) : esc(*p.birth_date);
  }
  h += row(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Birth date")), birth);
  h += row(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Sex")), sexText(p.sex));
  h += row(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Affected side")), sideText(p.affected_side));
  h += row(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Height / mass")),
           QStringLiteral("%1 m / %2 kg").arg(formatNumber(p.height_m, 2, l), formatNumber(p.mass_kg, 1, l)));
  QStringList ranges;
  for (int j = 0; j < kJoints; ++j) {
    const auto& r = p.prescribed_range[static_cast<std::size_t>(j)];
    ranges << (r ? pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "%1 %2° to %3°"))
                       .arg(jointLabel(j), degreesText(r->min_rad, 0, l), degreesText(r->max_rad, 0, l))
                 : pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "%1 not prescribed")).arg(jointLabel(j)));
  }
  h += row(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Prescribed range")),
           ranges.join(QStringLiteral("; ")).toHtmlEscaped());
  h += row(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Spasm sensitivity")), sensitivityText(p.spasm_sensitivity));
  if (patient.archived())
    h += row(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Archived")),
             formatDateTime(parseStoredTime(*patient.archived_at), l).toHtmlEscaped());
  h += QStringLiteral("</table>");

  // Each session's table.
  const auto& sessions = data_.progress.sessions;
  h += QStringLiteral("<h2>%1</h2>")
           .arg(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Sessions (%1)")).arg(l.toString(qlonglong(sessions.size()))));
  if (sessions.empty()) {
    h += QStringLiteral("<p>%1</p>").arg(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "No session yet.")).toHtmlEscaped());
  } else {
    // One group per session: a heading row (date, protocol, therapist, status, duration), then
    // a row per joint with its results.
    h += QStringLiteral("<table class='grid' border='1' cellspacing='0' cellpadding='2' width='100%'><thead><tr>");
    h += QStringLiteral("<th>%1</th>").arg(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Joint")).toHtmlEscaped());
    for (const TrendMetric m : kTrendMetrics)
      h += QStringLiteral("<th>%1 (%2)</th>").arg(metricShortName(m).toHtmlEscaped(), metricUnit(m).toHtmlEscaped());
    h += QStringLiteral("</tr></thead>");
    const int columns = 1 + static_cast<int>(kTrendMetrics.size());
    for (const auto& s : sessions) {
      h += QStringLiteral("<tr><td colspan='%1' class='s'><b>%2</b> · %3 · %4 · %5 · %6</td></tr>")
               .arg(columns)
               .arg(formatDateTime(parseStoredTime(s.date), l).toHtmlEscaped(), esc(s.protocol_name),
                    pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "therapist: %1"))
                        .arg(s.therapist ? QString::fromStdString(*s.therapist) : QStringLiteral("—"))
                        .toHtmlEscaped(),
                    statusText(s.status).toHtmlEscaped(),
                    pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "duration %1"))
                        .arg(formatDuration(s.duration_s))
                        .toHtmlEscaped());
      for (int j = 0; j < kJoints; ++j) {
        h += QStringLiteral("<tr><td>%1</td>").arg(jointLabel(j).toHtmlEscaped());
        for (const TrendMetric m : kTrendMetrics)
          h += QStringLiteral("<td class='n'>%1</td>")
                   .arg(formatNumber(metricValue(s.joints[static_cast<std::size_t>(j)], m), metricPrecision(m), l));
        h += QStringLiteral("</tr>");
      }
      if (s.note)  // the therapist's note, right under the session's results
        h += QStringLiteral("<tr><td colspan='%1'><i>%2</i> %3</td></tr>")
                 .arg(columns)
                 .arg(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Note by %1, %2:"))
                          .arg(s.note->author ? QString::fromStdString(*s.note->author) : QStringLiteral("—"),
                               formatDateTime(parseStoredTime(s.note->written_at), l))
                          .toHtmlEscaped(),
                      noteHtml(s.note->text));
    }
    h += QStringLiteral("</table>");
    h += QStringLiteral("<p class='sub'>%1</p>")
             .arg(pdfText(
                      QT_TRANSLATE_NOOP("ProgressPdf",
                                        "RTE: relative tracking error; MCV: maximal control value |u|; τh: estimated "
                                        "interaction torque; k, b: identified passive stiffness and viscosity. "
                                        "“—”: not computed or withheld."))
                      .toHtmlEscaped());
  }

  // Safety events and withheld passive fits, per session.
  QString notes;
  for (const auto& s : sessions) {
    QStringList lines;
    for (int j = 0; j < kJoints; ++j) {
      const auto& note = s.joints[static_cast<std::size_t>(j)].passive_fit_note;
      if (note)
        lines << pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "%1: k and b withheld (%2)"))
                     .arg(jointLabel(j), QString::fromStdString(*note))
                     .toHtmlEscaped();
    }
    const auto it = data_.safety_events.find(s.session_id);
    if (it != data_.safety_events.end())
      for (const auto& e : it->second)
        lines << pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "t = %1 s: %2"))
                     .arg(l.toString(e.t_s, 'f', 3), eventText(e))
                     .toHtmlEscaped();
    if (lines.isEmpty()) continue;
    notes += QStringLiteral("<p><b>%1</b> — %2<br/>%3</p>")
                 .arg(formatDateTime(parseStoredTime(s.date), l).toHtmlEscaped(), esc(s.protocol_name),
                      lines.join(QStringLiteral("<br/>")));
  }
  if (!notes.isEmpty())
    h += QStringLiteral("<h2>%1</h2>%2")
             .arg(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Safety events and withheld fits")).toHtmlEscaped(), notes);

  // The trend across sessions (database::computeTrend: the same numbers as `ulel report`).
  h += QStringLiteral("<h2>%1</h2>")
           .arg(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Trend across sessions")).toHtmlEscaped());
  h += QStringLiteral("<table class='grid' border='1' cellspacing='0' cellpadding='2' width='100%'><tr><th>%1</th>")
           .arg(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Joint")).toHtmlEscaped());
  const std::array<std::pair<TrendMetric, database::MetricTrend database::JointTrend::*>, 3> trended{
      std::pair{TrendMetric::Rte, &database::JointTrend::rte_percent},
      std::pair{TrendMetric::Stiffness, &database::JointTrend::stiffness_Nm_per_rad},
      std::pair{TrendMetric::Viscosity, &database::JointTrend::viscosity_Nms_per_rad}};
  for (const auto& [m, member] : trended)
    h += QStringLiteral("<th>%1 (%2): %3</th>")
             .arg(metricShortName(m).toHtmlEscaped(), metricUnit(m).toHtmlEscaped(),
                  pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "first → last (slope per session)")).toHtmlEscaped());
  h += QStringLiteral("</tr>");
  for (int j = 0; j < kJoints; ++j) {
    h += QStringLiteral("<tr><td>%1</td>").arg(jointLabel(j).toHtmlEscaped());
    for (const auto& [m, member] : trended) {
      const database::MetricTrend& t = data_.progress.trend[static_cast<std::size_t>(j)].*member;
      const int prec = metricPrecision(m);
      h += t.count == 0 ? QStringLiteral("<td class='n'>—</td>")
                        : QStringLiteral("<td class='n'>%1 → %2 (%3)</td>")
                              .arg(formatNumber(t.first, prec, l), formatNumber(t.last, prec, l),
                                   formatNumber(t.slope_per_session, prec + 1, l));
    }
    h += QStringLiteral("</tr>");
  }
  h += QStringLiteral("</table>");

  // The trend charts, two per row.
  h += QStringLiteral("<h2>%1</h2><table cellspacing='0' cellpadding='2'>")
           .arg(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Trend charts")).toHtmlEscaped());
  for (std::size_t i = 0; i < charts_.size(); ++i) {
    if (i % 2 == 0) h += QStringLiteral("<tr>");
    h += QStringLiteral("<td><img src='chart://%1' width='%2' height='%3'/></td>")
             .arg(metricKey(kTrendMetrics[i]))
             .arg(kChartWidth)
             .arg(kChartHeight);
    if (i % 2 == 1 || i + 1 == charts_.size()) h += QStringLiteral("</tr>");
  }
  h += QStringLiteral("</table>");

  // The therapist's notes of the patient record (the sessions' notes are in the sessions' table).
  h += QStringLiteral("<h2>%1</h2>")
           .arg(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Therapist's notes (patient record)")).toHtmlEscaped());
  h += p.notes.empty() ? QStringLiteral("<p>—</p>") : QStringLiteral("<p>%1</p>").arg(noteHtml(p.notes));
  h += QStringLiteral("</body></html>");
  return h;
}

void ProgressPdfBuilder::printDocument() {
  html_ = buildHtml();
  QTextDocument doc;
  doc.setDocumentMargin(0);
  QFont font = doc.defaultFont();
  font.setPointSizeF(8.5);
  doc.setDefaultFont(font);
  for (std::size_t i = 0; i < charts_.size(); ++i)
    doc.addResource(QTextDocument::ImageResource, QUrl(QStringLiteral("chart://%1").arg(metricKey(kTrendMetrics[i]))),
                    charts_[i]);
  doc.setHtml(html_);
  pdf_.clear();
  QBuffer buffer(&pdf_);
  buffer.open(QIODevice::WriteOnly);
  QPdfWriter writer(&buffer);
  writer.setTitle(pdfText(QT_TRANSLATE_NOOP("ProgressPdf", "Progress report — %1"))
                      .arg(QString::fromStdString(data_.progress.patient.data.name)));
  writer.setCreator(clinicName(data_));
  writer.setResolution(300);
  writer.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait, QMarginsF(0, 0, 0, 0)));
  doc.print(&writer);
}

void writeProgressPdf(const ReportData& data, const QString& author, const QString& path, const QLocale& locale) {
  checkExportTarget(path);  // refuse before the work
  ProgressPdfBuilder builder(data, author, locale);
  builder.buildAll();
  writeExportFile(path, builder.pdf());
}

}  // namespace ulel::app::report
