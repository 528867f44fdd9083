#pragma once

#include <QByteArray>
#include <QProcess>
#include <QStringList>

namespace ms::test {

// One run of the real motionsketch-cli, as a user or a pipeline script runs it. Header-only:
// MOTIONSKETCH_CLI_PATH is defined for each test, not for the support library.
struct CliRun
{
    int status = -1; // exit code, -1 after a crash or a timeout
    QByteArray out, err;
};

inline CliRun runCli(const QStringList &args)
{
    QProcess p;
    p.start(QStringLiteral(MOTIONSKETCH_CLI_PATH), args);
    p.waitForFinished(120000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

} // namespace ms::test
