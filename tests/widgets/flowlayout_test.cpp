// The plots' control rows wrap instead of widening the window (issue 13: 1280 x 720 screens).
#include "flowlayout.h"
#include "profileview.h"
#include "livedata.h"
#include "parameterpanel.h"
#include "waterfallview.h"

#include <QPushButton>
#include <QWidget>

#include <gtest/gtest.h>

using namespace radar::widgets;

TEST(FlowLayout, WrapsWhenNarrowAndAsksOnlyForTheWidestItem)
{
    QWidget w;
    auto *flow = new FlowLayout(4);
    w.setLayout(flow);
    QList<QPushButton *> buttons;
    for (int i = 0; i < 6; ++i) {
        buttons << new QPushButton(QStringLiteral("Button %1").arg(i), &w);
        buttons.back()->setFixedSize(100, 30);
        flow->addWidget(buttons.back());
    }
    EXPECT_EQ(flow->sizeHint().width(), 6 * 100 + 5 * 4) << "one row where there is room";
    EXPECT_EQ(flow->minimumSize().width(), 100) << "the widest item only";
    EXPECT_EQ(flow->heightForWidth(700), 30);
    EXPECT_EQ(flow->heightForWidth(210), 3 * 30 + 2 * 4) << "two per row";
    w.resize(210, flow->heightForWidth(210));
    flow->setGeometry(QRect(0, 0, 210, flow->heightForWidth(210)));
    EXPECT_EQ(buttons[1]->geometry().topLeft(), QPoint(104, 0));
    EXPECT_EQ(buttons[2]->geometry().topLeft(), QPoint(0, 34)) << "the third wraps";
    EXPECT_EQ(buttons[5]->geometry().topLeft(), QPoint(104, 68));
}

TEST(FlowLayout, ThePlotsAndTheParametersFitANarrowColumn)
{
    LiveData data;
    ProfileView view(&data);
    EXPECT_LE(view.minimumSizeHint().width(), 300) << "its controls wrap";
    EXPECT_GE(view.sizeHint().width(), view.minimumSizeHint().width());
    WaterfallView waterfall(&data);
    EXPECT_LE(waterfall.minimumSizeHint().width(), 300);
    // A third of a 1280-pixel screen, less the scroll bar: fields go below their labels.
    ParameterPanel parameters;
    EXPECT_LE(parameters.minimumSizeHint().width(), 300);
}
