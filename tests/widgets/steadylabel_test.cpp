// SteadyLabel: a text that changes many times a second keeps the widgets around it still.

#include "steadylabel.h"

#include <QApplication>
#include <QVBoxLayout>

#include <gtest/gtest.h>

using radar::widgets::SteadyLabel;

namespace {
const QString kLong = QStringLiteral("123,456 frames mapped, 0 without a usable pose (not mapped), 38 waiting");
const QString kShort = QStringLiteral("123,457 frames mapped");
constexpr int kWidth = 180;
} // namespace

TEST(SteadyLabel, KeepsItsTallestHeightForAWidthUntilReleased)
{
    QLabel plain;
    plain.setWordWrap(true);
    SteadyLabel steady;
    for (QLabel *l : {&plain, static_cast<QLabel *>(&steady)})
        l->setText(kLong);
    const int tall = steady.heightForWidth(kWidth);
    ASSERT_GT(tall, plain.fontMetrics().lineSpacing() * 3 / 2) << "the long text wraps at this width";
    for (QLabel *l : {&plain, static_cast<QLabel *>(&steady)})
        l->setText(kShort);
    EXPECT_LT(plain.heightForWidth(kWidth), tall) << "a plain label gives the lines back at once";
    EXPECT_EQ(steady.heightForWidth(kWidth), tall);
    // Another width is another height.
    EXPECT_LT(steady.heightForWidth(kWidth * 4), tall);
    steady.releaseHeight();
    EXPECT_EQ(steady.heightForWidth(kWidth), plain.heightForWidth(kWidth));
}

TEST(SteadyLabel, AWaitingLineThatComesAndGoesMovesNothingBelowIt)
{
    QWidget host;
    auto *layout = new QVBoxLayout(&host);
    auto *label = new SteadyLabel(&host);
    auto *below = new QWidget(&host);
    below->setMinimumHeight(50);
    layout->addWidget(label);
    layout->addWidget(below, 1);
    host.resize(kWidth, 300);
    label->setText(kShort);
    host.show();
    QApplication::processEvents();
    label->setText(kLong);
    QApplication::processEvents();
    const QRect settled = below->geometry();
    for (int i = 0; i < 10; ++i) {
        label->setText(i % 2 ? kLong : kShort);
        QApplication::processEvents();
        EXPECT_EQ(below->geometry(), settled) << "after text " << i;
    }
}
