#include "setupdiagram.h"

#include <QPainter>
#include <QPainterPath>
#include <QtMath>

namespace radar::wizards {

SetupDiagram::SetupDiagram(ProcedureKind kind, QWidget *parent) : QWidget(parent), m_kind(kind)
{
    setMinimumSize(420, 170);
}

void SetupDiagram::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    p.fillRect(rect(), palette().base());
    p.setPen(QPen(palette().mid().color()));
    p.drawRect(rect().adjusted(0, 0, -1, -1));
    // Drawn on a 520 x 200 canvas, scaled to the widget.
    const double s = std::min(width() / 520.0, height() / 200.0);
    p.translate((width() - 520 * s) / 2, (height() - 200 * s) / 2);
    p.scale(s, s);
    switch (m_kind) {
    case ProcedureKind::Beam: paintBeam(p); break;
    case ProcedureKind::Range: paintRange(p); break;
    case ProcedureKind::Materials: paintMaterials(p); break;
    case ProcedureKind::Visibility: paintVisibility(p); break;
    }
}

void SetupDiagram::drawSensor(QPainter &p, QPointF at, double headingDeg, const QString &label) const
{
    p.save();
    p.translate(at);
    p.rotate(-headingDeg);
    p.setPen(QPen(Qt::black, 1.5));
    p.setBrush(QColor(70, 110, 160));
    p.drawRoundedRect(QRectF(-14, -10, 20, 20), 3, 3);
    p.setBrush(QColor(230, 180, 60));
    p.drawRect(QRectF(6, -8, 5, 16)); // the antenna face
    p.restore();
    p.setPen(Qt::black);
    p.drawText(QRectF(at.x() - 60, at.y() + 16, 120, 18), Qt::AlignCenter, label);
}

void SetupDiagram::drawReflector(QPainter &p, QPointF at, const QString &label) const
{
    QPainterPath tri;
    tri.moveTo(at + QPointF(-8, 0));
    tri.lineTo(at + QPointF(8, -12));
    tri.lineTo(at + QPointF(8, 12));
    tri.closeSubpath();
    p.setPen(QPen(Qt::black, 1.5));
    p.setBrush(QColor(200, 200, 210));
    p.drawPath(tri);
    p.drawText(QRectF(at.x() - 60, at.y() + 16, 120, 18), Qt::AlignCenter, label);
}

void SetupDiagram::drawDistance(QPainter &p, QPointF from, QPointF to, const QString &label) const
{
    p.setPen(QPen(QColor(90, 90, 90), 1));
    p.drawLine(from, to);
    const QPointF d = (to - from) / std::max(1.0, std::hypot(to.x() - from.x(), to.y() - from.y()));
    const QPointF n(-d.y(), d.x());
    for (const auto &[tip, dir] : {std::pair{from, d}, std::pair{to, -d}}) {
        p.drawLine(tip, tip + dir * 7 + n * 3);
        p.drawLine(tip, tip + dir * 7 - n * 3);
    }
    const QPointF mid = (from + to) / 2;
    p.drawText(QRectF(mid.x() - 90, mid.y() - 20, 180, 16), Qt::AlignCenter, label);
}

void SetupDiagram::drawBeam(QPainter &p, QPointF from, double headingDeg, double length) const
{
    const double h = qDegreesToRadians(-headingDeg), half = qDegreesToRadians(13.0);
    QPainterPath cone;
    cone.moveTo(from);
    cone.lineTo(from + QPointF(std::cos(h - half), std::sin(h - half)) * length);
    cone.lineTo(from + QPointF(std::cos(h + half), std::sin(h + half)) * length);
    cone.closeSubpath();
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(120, 170, 230, 60));
    p.drawPath(cone);
}

void SetupDiagram::paintBeam(QPainter &p) const
{
    const QPointF sensor(90, 100), target(420, 100);
    drawBeam(p, sensor, 0, 340);
    p.setPen(QPen(QColor(200, 80, 40), 1.5));
    p.setBrush(Qt::NoBrush);
    p.drawArc(QRectF(sensor.x() - 40, sensor.y() - 40, 80, 80), -40 * 16, 80 * 16);
    p.drawText(QRectF(sensor.x() + 30, sensor.y() - 62, 160, 16), tr("pan / tilt"));
    drawSensor(p, sensor, 0, tr("sensor on the pan-tilt unit"));
    drawReflector(p, target, tr("corner reflector"));
    drawDistance(p, sensor + QPointF(0, 50), target + QPointF(0, 50), tr("2-6 m, same height, free space around"));
}

void SetupDiagram::paintRange(QPainter &p) const
{
    const QPointF start(80, 100), target(450, 100);
    p.setPen(QPen(QColor(120, 120, 120), 4));
    p.drawLine(QPointF(40, 100), QPointF(330, 100)); // the rail
    drawBeam(p, start, 0, 370);
    drawSensor(p, start, 0, tr("sensor on the stage (start)"));
    drawSensor(p, QPointF(230, 100), 0, tr("moved along boresight"));
    drawReflector(p, target, tr("target"));
    drawDistance(p, start + QPointF(0, -40), target + QPointF(0, -40), tr("target distance (tape measure)"));
}

void SetupDiagram::paintMaterials(QPainter &p) const
{
    const QPointF sensor(60, 100), sample(270, 100), target(440, 100);
    drawBeam(p, sensor, 0, 380);
    drawSensor(p, sensor, 0, tr("sensor"));
    p.setPen(QPen(QColor(140, 90, 40), 6));
    p.drawLine(sample + QPointF(0, -45), sample + QPointF(0, 45));
    p.setPen(Qt::black);
    p.drawText(QRectF(sample.x() - 70, sample.y() + 50, 140, 18), Qt::AlignCenter, tr("sample across the beam"));
    drawReflector(p, target, tr("corner reflector"));
    drawDistance(p, sensor + QPointF(0, -60), sample + QPointF(0, -60), tr("3 m"));
    drawDistance(p, sample + QPointF(0, -60), target + QPointF(0, -60), tr("2 m"));
}

void SetupDiagram::paintVisibility(QPainter &p) const
{
    const QPointF spot(430, 100);
    p.setPen(QPen(QColor(150, 80, 60), 8));
    p.drawLine(QPointF(440, 20), QPointF(440, 180)); // the surface
    p.setPen(QPen(QColor(200, 80, 40), 1, Qt::DashLine));
    p.setBrush(Qt::NoBrush);
    p.drawArc(QRectF(spot.x() - 132, spot.y() - 132, 264, 264), 90 * 16, 180 * 16);
    for (double a : {-40.0, 0.0, 40.0}) {
        const double r = qDegreesToRadians(a);
        const QPointF at = spot - QPointF(std::cos(r), std::sin(r)) * 132;
        drawBeam(p, at, -a, 120);
        drawSensor(p, at, -a, a == 0 ? tr("sensor, aimed at the spot") : QString());
    }
    p.setPen(Qt::black);
    p.setBrush(Qt::red);
    p.drawEllipse(spot, 4, 4);
    p.drawText(QRectF(330, 20, 100, 16), Qt::AlignRight, tr("flat surface"));
    p.drawText(QRectF(250, 160, 170, 16), Qt::AlignRight, tr("same distance at every angle"));
}

} // namespace radar::wizards
