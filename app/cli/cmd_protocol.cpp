// rollbench-cli protocol: the test protocol PDF of a session, optionally signed.
#include <QJsonArray>
#include <cstdio>

#include "cli_password.h"
#include "command_line.h"
#include "commands.h"
#include "report/protocol.h"

namespace rb::cli {
namespace {

const char* kSynopsis =
    "rollbench-cli protocol SESSION.rbsession --out FILE.pdf [--sign] [--language en|ru] "
    "[--authorised-by NAME] [--title TEXT] [--replaces ID --reason TEXT] [--nss DIR] [--nickname "
    "NAME] "
    "[--password-file FILE | --ask-password] [--import-p12 FILE.p12 [--p12-password-file FILE]] "
    "[--no-record] [--json]";

void declareOptions(CommandLine& cl) {
  cl.addValue("out", "FILE.pdf", "the protocol to write");
  cl.addFlag("sign",
             "sign it with the lab's certificate (first run: a self-signed test certificate)");
  cl.addValue("language", "en|ru", "language of the protocol (default en)");
  cl.addValue("authorised-by", "NAME", "the person authorising the protocol");
  cl.addValue("title", "TEXT", "their title, e.g. 'Head of laboratory'");
  cl.addValue("replaces", "ID", "an amended protocol: the id of the protocol it replaces");
  cl.addValue("reason", "TEXT", "with --replaces: why it is amended");
  cl.addValue(
      "nss", "DIR",
      "the lab's NSS certificate database (default: $ROLLBENCH_NSS_DIR or the user data dir)");
  cl.addValue("nickname", "NAME", "the certificate to sign with (default: the first)");
  declarePasswordOptions(cl);
  cl.addValue("import-p12", "FILE.p12", "import the lab's certificate from PKCS#12 first");
  cl.addValue("p12-password-file", "FILE",
              "the PKCS#12 file's password: the first line of FILE (else asked)");
  cl.addFlag("no-record", "do not record the protocol in the session");
  cl.addFlag("json", "print one JSON object");
}

}  // namespace

int runProtocol(const QStringList& args) {
  CommandLine cl("protocol", kSynopsis);
  declareOptions(cl);
  if (!cl.parse(args)) return kOk;
  if (cl.positional().size() != 1)
    throw CliError("protocol: name one SESSION.rbsession\nusage: " + std::string(kSynopsis));
  report::IssueOptions o;
  const auto language =
      report::parseLanguage(cl.isSet("language") ? cl.value("language") : QStringLiteral("en"));
  if (!language) throw CliError("protocol: --language must be en or ru");
  o.protocol.language = *language;
  o.protocol.authorisedBy = cl.value("authorised-by");
  o.protocol.authoriserTitle = cl.value("title");
  o.protocol.replaces = cl.value("replaces");
  o.protocol.amendmentReason = cl.value("reason");
  if (!o.protocol.replaces.isEmpty() && o.protocol.amendmentReason.isEmpty())
    throw CliError("protocol: an amended protocol (--replaces) must state why (--reason)");
  if (cl.isSet("nss")) o.nssDirectory = cl.value("nss");
  o.sign = cl.isSet("sign");
  o.nickname = cl.value("nickname");
  o.password = databasePassword(cl);
  o.recordInSession = !cl.isSet("no-record");
  if (cl.isSet("import-p12")) {
    const auto p12Password = readPassword(cl, "p12-password-file", !cl.isSet("p12-password-file"),
                                          "Password of the PKCS#12 file: ");
    o.nickname =
        report::importPkcs12(cl.value("import-p12"), p12Password, o.nssDirectory, o.password);
  }
  const auto issued = report::issueProtocol(cl.positional()[0], cl.required("out"), o);
  if (cl.isSet("json")) {
    printJson({{"protocol_id", issued.protocolId},
               {"out", issued.path},
               {"pages", issued.pages},
               {"signed", issued.isSigned},
               {"self_signed_certificate", issued.selfSigned},
               {"signer", issued.signer},
               {"conformity", issued.conformity},
               {"deviations", QJsonArray::fromStringList(issued.deviations)}});
    return kOk;
  }
  std::printf("Protocol   %s: %s (%d pages)\n", qPrintable(issued.protocolId),
              qPrintable(issued.path), issued.pages);
  std::printf("Conformity %s\n", qPrintable(issued.conformity));
  for (const auto& d : issued.deviations) std::printf("Deviation  %s\n", qPrintable(d));
  if (issued.isSigned)
    std::printf(
        "Signed     by %s%s\n", qPrintable(issued.signer),
        issued.selfSigned ? "  -- SELF-SIGNED TEST CERTIFICATE, not a lab certificate" : "");
  return kOk;
}

}  // namespace rb::cli
