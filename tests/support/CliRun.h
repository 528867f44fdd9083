#pragma once

#include <QByteArray>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStringList>

namespace ms::test {

// One run of the real motionsketch-cli, as a user or a pipeline script runs it. Header-only:
// MOTIONSKETCH_CLI_PATH is defined for each test, not for the support library.
struct CliRun
{
    int status = -1; // exit code, -1 after a crash or a timeout
    QByteArray out, err;
};

// Messages in `language` ("en", "ja"), whatever the machine's locale.
inline CliRun runCliIn(const QString &language, const QStringList &args)
{
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("LANGUAGE"), language);
    env.insert(QStringLiteral("LC_MESSAGES"),
               language == u"ja" ? QStringLiteral("ja_JP.UTF-8") : QStringLiteral("C.UTF-8"));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(MOTIONSKETCH_CLI_PATH), args);
    p.waitForFinished(120000);
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(),
            p.readAllStandardError()};
}

// In English: the tests compare the messages.
inline CliRun runCli(const QStringList &args)
{
    return runCliIn(QStringLiteral("en"), args);
}

} // namespace ms::test
