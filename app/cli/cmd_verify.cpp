// rollbench-cli verify: the embedded signature of a protocol PDF; non-zero exit when it fails.
#include <QJsonArray>
#include <cstdio>

#include "command_line.h"
#include "commands.h"
#include "report/signing.h"

namespace rb::cli {

int runVerify(const QStringList& args) {
  const char* synopsis = "rollbench-cli verify FILE.pdf [--nss DIR] [--no-cert-check] [--json]";
  CommandLine cl("verify", synopsis);
  cl.addValue("nss", "DIR",
              "NSS database whose trust decides the certificate (default: the lab's)");
  cl.addFlag("no-cert-check",
             "check the signature and the digest only, not the certificate's trust");
  cl.addFlag("json", "print one JSON object");
  if (!cl.parse(args)) return kOk;
  if (cl.positional().size() != 1)
    throw CliError(std::string("verify: name one FILE.pdf\nusage: ") + synopsis);
  const report::CertificateStore store(cl.isSet("nss") ? cl.value("nss")
                                                       : report::defaultNssDirectory());
  const auto r = report::verifyPdf(cl.positional()[0], store, !cl.isSet("no-cert-check"));
  if (cl.isSet("json")) {
    printJson({{"ok", r.ok()},
               {"signature_present", r.signaturePresent},
               {"signature_valid", r.signatureValid},
               {"signature_status", r.signatureStatus},
               {"covers_whole_document", r.coversWholeDocument},
               {"certificate_status", r.certificateStatus},
               {"self_signed", r.selfSigned},
               {"signer", r.signer},
               {"signing_time", r.signingTime},
               {"problems", QJsonArray::fromStringList(r.problems)}});
  } else {
    if (r.signaturePresent) {
      std::printf("Signer       %s%s\n", qPrintable(r.signer),
                  r.selfSigned ? "  (self-signed test certificate)" : "");
      std::printf("Signed at    %s\n", qPrintable(r.signingTime));
      std::printf("Signature    %s; %s\n", qPrintable(r.signatureStatus),
                  r.coversWholeDocument ? "covers the whole document"
                                        : "does NOT cover the whole document");
      std::printf("Certificate  %s\n", qPrintable(r.certificateStatus));
    }
    for (const auto& p : r.problems) std::printf("FAILED       %s\n", qPrintable(p));
    std::printf("%s\n", r.ok() ? "signature verifies" : "VERIFICATION FAILED");
  }
  return r.ok() ? kOk : kFailed;
}

}  // namespace rb::cli
