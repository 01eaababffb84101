// The robot tests' main: one QCoreApplication for all tests (the link and the test
// server run on its event loop; no display needed).
#include <QCoreApplication>
#include <gtest/gtest.h>

int main(int argc, char **argv) {
    ::testing::InitGoogleTest(&argc, argv);
    QCoreApplication app(argc, argv);
    return RUN_ALL_TESTS();
}
