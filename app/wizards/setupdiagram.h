#pragma once
// A small drawing of how to set up a procedure, seen from above: the sensor, the devices, the
// target and the distances that matter. Painted with QPainter so its labels are translated.

#include "procedurekind.h"

#include <QWidget>

namespace radar::wizards {

class SetupDiagram : public QWidget {
    Q_OBJECT
public:
    explicit SetupDiagram(ProcedureKind kind, QWidget *parent = nullptr);
    QSize sizeHint() const override { return {520, 200}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    void drawSensor(QPainter &p, QPointF at, double headingDeg, const QString &label) const;
    void drawReflector(QPainter &p, QPointF at, const QString &label) const;
    void drawDistance(QPainter &p, QPointF from, QPointF to, const QString &label) const;
    void drawBeam(QPainter &p, QPointF from, double headingDeg, double length) const;
    void paintBeam(QPainter &p) const;
    void paintRange(QPainter &p) const;
    void paintMaterials(QPainter &p) const;
    void paintVisibility(QPainter &p) const;

    ProcedureKind m_kind;
};

} // namespace radar::wizards
