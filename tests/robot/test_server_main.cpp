// yalta_rosbridge_test_server [PORT]: the tests' rosbridge v2 server on loopback, alone,
// to try `yalta run --robot ws://127.0.0.1:PORT --bridge plans/connecteurs.bridge.json`
// by hand without a robot. Every goal succeeds after 200 ms; /bras1/grasp aborts when
// YALTA_TEST_ABORT is set. Runs until killed.
#include "rosbridge_test_server.h"

#include <QCoreApplication>
#include <cstdio>

int main(int argc, char **argv) {
    QCoreApplication app(argc, argv);
    quint16 port = argc > 1 ? static_cast<quint16>(std::atoi(argv[1])) : 9090;
    yalta::robot::test::RosbridgeTestServer server(nullptr, port);
    using Play = yalta::robot::test::RosbridgeTestServer::Play;
    server.setDefault({Play::Succeed, 200, ""});
    if (qEnvironmentVariableIsSet("YALTA_TEST_ABORT"))
        server.setBehaviour("/bras1/grasp", {Play::Abort, 100, "the gripper slipped"});
    std::printf("%s\n", server.url().c_str());
    std::fflush(stdout);
    return app.exec();
}
