// The PDF report (--pdf): title, date, server identity, configuration, the procedure's plots and
// tables, rendered with QPdfWriter from the report JSON alone (so `analyse` gives the same
// figures). Built only where Qt Gui is available.
#include "pdfreport.h"

#include "pdfplot.h"

#include <QDateTime>
#include <QGuiApplication>
#include <QPageSize>
#include <QPdfWriter>

#include <cmath>
#include <memory>

namespace radar::characterize {

namespace {

using nlohmann::json;

const QColor kBlue(31, 119, 180), kOrange(255, 127, 14), kGreen(44, 160, 44);

QString text(const json &v)
{
    if (v.is_string())
        return QString::fromStdString(v.get<std::string>());
    if (v.is_number_float())
        return QString::number(v.get<double>(), 'g', 6);
    return QString::fromStdString(v.dump());
}

double num(const json &v)
{
    return v.is_number() ? v.get<double>() : std::nan("");
}

class Page {
public:
    Page(QPdfWriter &writer, QPainter &p) : m_writer(writer), m_p(p) {}
    double width() const { return m_p.window().width(); }
    void line(const QString &s, bool bold = false)
    {
        room(18);
        QFont f = m_p.font();
        f.setBold(bold);
        m_p.save();
        m_p.setFont(f);
        m_p.drawText(QRectF(0, m_y, width(), 18), Qt::AlignLeft | Qt::AlignVCenter, s);
        m_p.restore();
        m_y += 18;
    }
    QRectF figure(double height)
    {
        room(height);
        QRectF r(0, m_y, width(), height);
        m_y += height + 10;
        return r;
    }
    void gap(double h) { m_y += h; }

private:
    void room(double h)
    {
        if (m_y + h > m_p.window().height()) {
            m_writer.newPage();
            m_y = 0;
        }
    }
    QPdfWriter &m_writer;
    QPainter &m_p;
    double m_y = 0;
};

void crossSection(Page &page, QPainter &p, const json &report, const char *key, const char *axis, const char *which)
{
    const json &c = report[key];
    if (!c.is_object())
        return;
    PlotSeries s{{}, {}, kBlue, false, {}};
    const json &nodes = report["nodes"];
    const char *other = std::string(axis) == "pan_deg" ? "tilt_deg" : "pan_deg";
    // The cross-section's nodes: those at the other axis' angle of the maximum.
    double at = 0;
    for (const auto &n : nodes) {
        if (num(n["level_db"]) == 0.0)
            at = num(n[other]);
    }
    for (const auto &n : nodes) {
        if (num(n[other]) == at) {
            s.x.push_back(num(n[axis]));
            s.y.push_back(num(n["level_db"]));
        }
    }
    drawPlot(p, page.figure(230), {QString(which) + " cross-section", QString(axis).replace("_deg", "") + " (deg)",
                                   "level (dB)", {s}});
    QString lobes;
    for (const auto &l : c["sidelobes"])
        lobes += QString(" %1 deg at %2 dB;").arg(text(l["angle_deg"]), QString::number(num(l["level_db"]), 'f', 1));
    page.line(QString("%1: half-power width %2 deg, peak at %3 deg; sidelobes:%4")
                  .arg(which, QString::number(num(c["width_deg"]), 'f', 2), text(c["peak_deg"]), lobes.isEmpty() ? " none" : lobes));
}

void beam(Page &page, QPainter &p, const json &r)
{
    std::vector<double> x, y, l;
    for (const auto &n : r["nodes"]) {
        x.push_back(num(n["pan_deg"]));
        y.push_back(num(n["tilt_deg"]));
        l.push_back(num(n["level_db"]));
    }
    if (r["horizontal"].is_object() && r["vertical"].is_object())
        drawMesh(p, page.figure(300), "Beam map (dB relative to the strongest node)", x, y, l);
    crossSection(page, p, r, "horizontal", "pan_deg", "Horizontal");
    crossSection(page, p, r, "vertical", "tilt_deg", "Vertical");
}

void range(Page &page, QPainter &p, const json &r)
{
    PlotSeries measured{{}, {}, kBlue, true, "maximum bin"}, refined{{}, {}, kOrange, true, "refined"};
    for (const auto &s : r["steps"]) {
        for (const auto &v : s["measured_m"]) {
            measured.x.push_back(num(s["true_m"]));
            measured.y.push_back(num(v) - num(s["true_m"]));
        }
        for (const auto &v : s["refined_m"]) {
            refined.x.push_back(num(s["true_m"]));
            refined.y.push_back(num(v) - num(s["true_m"]));
        }
    }
    drawPlot(p, page.figure(260), {"Estimated minus true range", "true range (m)", "error (m)", {measured, refined}});
    for (const char *k : {"error", "refined_error"}) {
        const json &e = r[k];
        page.line(QString("%1: mean %2 m, std %3 m, RMS %4 m over %5 frames")
                      .arg(k, QString::number(num(e["mean_m"]), 'f', 4), QString::number(num(e["std_m"]), 'f', 4),
                           QString::number(num(e["rms_m"]), 'f', 4), text(e["n"])));
    }
    page.line(QString("fit of the refined estimates: measured = %1 x true + %2 m")
                  .arg(QString::number(num(r["fit"]["scale"]), 'f', 5), QString::number(num(r["fit"]["offset_m"]), 'f', 4)));
}

void materials(Page &page, QPainter &p, const json &r)
{
    std::vector<Bar> bars;
    for (const auto &s : r["samples"])
        bars.push_back({text(s["name"]), {num(s["transmittance_db"]), num(s["reflectivity_db"])}});
    drawBars(p, page.figure(280), "Materials", {"transmittance", "reflectivity"}, {kBlue, kOrange}, bars);
    page.line(QString("reference (air): reflector at %1 dBFS").arg(QString::number(num(r["reference_db"]), 'f', 2)));
    page.line("sample, transmittance (dB), reflectivity (dB)", true);
    for (const auto &s : r["samples"])
        page.line(QString("%1, %2, %3").arg(text(s["name"]), QString::number(num(s["transmittance_db"]), 'f', 2),
                                             QString::number(num(s["reflectivity_db"]), 'f', 2)));
}

void visibility(Page &page, QPainter &p, const json &r)
{
    PlotSeries s{{}, {}, kGreen, false, {}};
    for (const auto &a : r["angles"]) {
        s.x.push_back(num(a["angle_deg"]));
        s.y.push_back(num(a["level_db"]));
    }
    drawPlot(p, page.figure(260), {"Level against angle (" + text(r["material"]) + ")", "angle (deg)", "level (dB)", {s}});
    page.line(QString("visibility (full width at -3 dB): %1 deg; diffuse floor: %2 dB")
                  .arg(QString::number(num(r["visibility_deg"]), 'f', 1), QString::number(num(r["diffuse_db"]), 'f', 1)));
}

bool render(QPdfWriter &writer, const json &r)
{
    QPainter p(&writer);
    if (!p.isActive())
        return false;
    QFont font("DejaVu Sans");
    font.setPointSizeF(8);
    p.setFont(font);
    Page page(writer, p);
    page.line("Characterization report: " + text(r["procedure"]), true);
    page.line("Date: " + QDateTime::currentDateTimeUtc().toString(Qt::ISODate));
    page.line("Server: " + text(r["server"]));
    page.line("Recording: " + text(r["recording"]));
    page.gap(6);
    page.line("Configuration", true);
    QString row;
    int n = 0;
    for (const auto &[key, value] : r["config"].items()) {
        row += QString::fromStdString(key) + " = " + text(value) + "    ";
        if (++n % 4 == 0) {
            page.line(row);
            row.clear();
        }
    }
    if (!row.isEmpty())
        page.line(row);
    page.gap(16);
    const std::string procedure = r.value("procedure", "");
    if (procedure == "beam")
        beam(page, p, r);
    else if (procedure == "range")
        range(page, p, r);
    else if (procedure == "materials")
        materials(page, p, r);
    else if (procedure == "visibility")
        visibility(page, p, r);
    return true;
}

} // namespace

// Qt's own notes (XDG_RUNTIME_DIR not set, font fallbacks) are not the program's messages: a
// failure is reported by the return value, in one sentence.
void quietQt(QtMsgType, const QMessageLogContext &, const QString &) {}

bool writePdfReport(const json &report, const std::string &path, std::string &error)
{
    const QtMessageHandler previous = qInstallMessageHandler(quietQt);
    struct Restore {
        QtMessageHandler handler;
        ~Restore() { qInstallMessageHandler(handler); }
    } restore{previous};
    // Fonts need a QGuiApplication; a command-line tool has no display, so offscreen unless set.
    std::unique_ptr<QGuiApplication> app;
    if (!QGuiApplication::instance()) {
        if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
            qputenv("QT_QPA_PLATFORM", "offscreen");
        static int argc = 1;
        static char name[] = "radar-characterize";
        static char *argv[] = {name, nullptr};
        app = std::make_unique<QGuiApplication>(argc, argv);
    }
    QPdfWriter writer(QString::fromStdString(path));
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
    writer.setTitle("Characterization report: " + text(report.value("procedure", json("?"))));
    writer.setCreator("radar-characterize");
    writer.setResolution(72); // one unit per point: the layout and the fonts' sizes agree
    if (render(writer, report))
        return true;
    error = "cannot write the PDF report " + path;
    return false;
}

} // namespace radar::characterize
