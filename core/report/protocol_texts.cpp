#include "report/protocol_texts.h"

#include "report/protocol.h"

namespace rb::report {
namespace {

ProtocolTexts english() {
  ProtocolTexts t;
  t.title = "Test report: dynamic error of a navigation sensor under ship roll motion";
  t.protocolNo = "Protocol";
  t.pageOf = "Page %1 of %2";
  t.endOfReport = "End of report";
  t.amendment = "Amended protocol: it replaces protocol %1. Reason: %2";
  t.clause = "ISO/IEC 17025:2017 7.8.2.1";
  t.secLab = "1. Laboratory";
  t.secCustomer = "2. Customer";
  t.secItem = "3. Item tested";
  t.secDates = "4. Dates and sampling";
  t.secMethod = "5. Method and conditions";
  t.secResults = "6. Results";
  t.secDeviations = "7. Deviations from the method";
  t.secConformity = "8. Decision rule and statement of conformity";
  t.secAuthorisation = "9. Authorisation";
  t.name = "Name";
  t.address = "Address";
  t.contact = "Contact";
  t.location = "Location of the work";
  t.notStated = "not stated";
  t.deviceType = "Type";
  t.model = "Model";
  t.manufacturer = "Manufacturer";
  t.serial = "Serial number";
  t.firmware = "Firmware";
  t.description = "Description";
  t.condition = "Condition on receipt";
  t.received = "Date received";
  t.tested = "Date(s) tested";
  t.issued = "Date of issue";
  t.sampling = "Sampling";
  t.samplingText =
      "Not applicable: the item was submitted by the customer; the laboratory did no sampling.";
  t.method = "Method";
  t.methodText = QString::fromUtf8(
      "Dynamic error by the correlation and spectral method of D. G. Gryazin and O. O. Belova, "
      "\"Experimental method for estimating the dynamic error of devices and sensors under their "
      "operating "
      "conditions\", Sci. Tech. J. Inf. Technol. Mech. Opt. 23(3), 2023, 652\u2013658, "
      "doi:10.17586/2226-1494-2023-23-3-652-658.");
  t.software = "Software";
  t.parameters = "Analysis parameters";
  t.stand = "Motion stand";
  t.calibration = "Stand calibration";
  t.encoderUncertainty = "Reference angle standard uncertainty";
  t.environment = "Environment";
  t.profile = "Test profile";
  t.operatorName = "Operator";
  t.results = "Dynamic error (stage 2)";
  t.sigma = QString::fromUtf8("Dynamic error RMS \u03c3");
  t.ci = "95 % confidence interval of \u03c3";
  t.dof = "Equivalent degrees of freedom";
  t.bias = "Bias (static error, removed)";
  t.biasUncertainty = "expanded uncertainty U (k = 2)";
  t.bandRms = "RMS in the working band";
  t.record = "Record";
  t.lag = "Correlation interval M, lag window";
  t.latency = "Apparent latency";
  t.motionShare = "Share of the variance explained by the motion";
  t.checks = "Cross-checks (sample RMS, Welch RMS)";
  t.drift = "Low-frequency drift share";
  t.hfNoise = "High-frequency noise share";
  t.flags = "Flags";
  t.peaks = "Error peaks";
  t.linearity = "Linearity (stage 1): gain K(T, A)";
  t.linearityHeaders = "T, s|A, deg|K|U(K)|phase, deg|U(\u03c6), deg|resid., deg|THD|pass|decision";
  t.linearityNote =
      "U(K), U(\u03c6): expanded uncertainties U = k u with k = 2 (about 95 %; JCGM 100:2008), "
      "from the least-squares covariance of the sine fits of reference and device and the "
      "residuals' spectra at the period; \u2014 where the stored point carries none. A point "
      "passes when |K \u2212 1| does not exceed the tolerance; its decision by guarded acceptance "
      "(guard band w = U) is yes when |K \u2212 1| + U does not exceed it, no when "
      "|K \u2212 1| \u2212 U does, otherwise undecided (no statement possible).";
  t.noStatement = "undecided";
  t.linearitySummary = "Mean K = %1 \u00b1 %2 (tolerance \u00b1%3): %4";
  t.yes = "yes";
  t.no = "no";
  t.diagnostics = "Diagnostics";
  t.relateOnly = "The results relate only to the item tested.";
  t.external = "No results in this protocol come from external providers.";
  t.externalImported =
      "The records analysed were supplied as files and not recorded on this laboratory's stand: "
      "%1.";
  t.decisionRule = QString::fromUtf8(
      "Decision rule (ISO/IEC 17025:2017 7.8.6; ILAC-G8:09/2019, guarded acceptance with guard "
      "band w = U): "
      "the item conforms when \u03c3 + U does not exceed the specified tolerance T, U being the "
      "expanded "
      "uncertainty of \u03c3 (JCGM 100:2008) with coverage factor k for about 95 %; it does not "
      "conform when "
      "\u03c3 \u2212 U exceeds T; otherwise no statement of conformity is possible.");
  t.conforms =
      "CONFORMS: \u03c3 = %1\u00b0 with U = %2\u00b0 (k = %3); \u03c3 + U does not exceed T = "
      "%4\u00b0.";
  t.notConforms =
      "DOES NOT CONFORM: \u03c3 = %1\u00b0 exceeds T = %4\u00b0 by more than U = %2\u00b0 (k = "
      "%3).";
  t.inconclusive =
      "NO STATEMENT OF CONFORMITY: T = %4\u00b0 lies within \u03c3 \u00b1 U = %1\u00b0 \u00b1 "
      "%2\u00b0 (k = %3).";
  t.expanded = "Expanded uncertainty of \u03c3 (JCGM 100:2008)";
  t.expandedValue = QString::fromUtf8("U = %1, k = %2 (\u03bd_eff = %3), u_c = %4");
  t.runIncomplete = "The dynamic run did not complete: no statement of conformity is made.";
  t.noTolerance = "No tolerance is specified for the item: no statement of conformity is made.";
  t.linearityFailed = "DOES NOT CONFORM: the linearity stage failed, so the channel is not linear.";
  t.noLinearity = "No linearity stage (stage 1 of the method) is recorded in the session.";
  t.runStatus = "The dynamic run ended as %1: %2.";
  t.noProgram = "No stand program with harmonics is recorded: the target spectrum cannot be shown.";
  t.revision =
      "The results are from analysis revision %1 (%2); the original revision is kept in the "
      "session.";
  t.integrity = "The session file reports integrity issues: %1.";
  t.noDynamic = "No dynamic-error result is recorded in the session.";
  t.none = "None.";
  t.authorisedBy = "Authorised by";
  t.signedWith =
      "This protocol is signed electronically (embedded PDF signature, CMS, SHA-256) with the "
      "certificate: %1.";
  t.testCertificate =
      "WARNING: signed with a SELF-SIGNED TEST CERTIFICATE that no certification authority issued "
      "to the "
      "laboratory. The signature shows that the document is unchanged, not who issued it.";
  t.notSigned = "This protocol is not signed electronically.";
  t.psdTitle = "Error power spectral density G(f)";
  t.frequency = "Frequency, Hz";
  t.psdUnit = "G, deg\u00b2/Hz";
  t.amplitudeTitle = "Amplitude spectra: target (program) and reproduced (stand)";
  t.amplitudeUnit = "Amplitude, deg";
  t.target = "target";
  t.reproduced = "reproduced";
  t.band = "working band";
  return t;
}

ProtocolTexts russian() {
  ProtocolTexts t;
  t.title = "Протокол испытаний: динамическая погрешность навигационного датчика при качке судна";
  t.protocolNo = "Протокол";
  t.pageOf = "Страница %1 из %2";
  t.endOfReport = "Конец протокола";
  t.amendment = "Изменённый протокол: заменяет протокол %1. Причина: %2";
  t.clause = "ISO/IEC 17025:2017 7.8.2.1";
  t.secLab = "1. Лаборатория";
  t.secCustomer = "2. Заказчик";
  t.secItem = "3. Объект испытаний";
  t.secDates = "4. Даты и отбор образцов";
  t.secMethod = "5. Методика и условия";
  t.secResults = "6. Результаты";
  t.secDeviations = "7. Отступления от методики";
  t.secConformity = "8. Правило принятия решения и заключение о соответствии";
  t.secAuthorisation = "9. Утверждение";
  t.name = "Наименование";
  t.address = "Адрес";
  t.contact = "Контакты";
  t.location = "Место проведения работ";
  t.notStated = "не указано";
  t.deviceType = "Тип";
  t.model = "Модель";
  t.manufacturer = "Изготовитель";
  t.serial = "Заводской номер";
  t.firmware = "Версия ПО прибора";
  t.description = "Описание";
  t.condition = "Состояние при поступлении";
  t.received = "Дата поступления";
  t.tested = "Дата(ы) испытаний";
  t.issued = "Дата выпуска";
  t.sampling = "Отбор образцов";
  t.samplingText =
      "Не применимо: объект представлен заказчиком; лаборатория отбор образцов не проводила.";
  t.method = "Методика";
  t.methodText =
      "Динамическая погрешность определена корреляционно-спектральным методом Д. Г. Грязина и "
      "О. О. Беловой: «Экспериментальный метод оценки динамической погрешности приборов и датчиков "
      "в "
      "условиях их эксплуатации», Научно-технический вестник информационных технологий, механики и "
      "оптики, 23(3), 2023, с. 652–658, doi:10.17586/2226-1494-2023-23-3-652-658.";
  t.software = "Программное обеспечение";
  t.parameters = "Параметры обработки";
  t.stand = "Стенд";
  t.calibration = "Калибровка стенда";
  t.encoderUncertainty = "Стандартная неопределённость опорного угла";
  t.environment = "Условия окружающей среды";
  t.profile = "Программа испытаний";
  t.operatorName = "Оператор";
  t.results = "Динамическая погрешность (этап 2)";
  t.sigma = "СКО динамической погрешности σ";
  t.ci = "95 % доверительный интервал σ";
  t.dof = "Эквивалентное число степеней свободы";
  t.bias = "Систематическая составляющая (исключена)";
  t.biasUncertainty = "расширенная неопределённость U (k = 2)";
  t.bandRms = "СКО в рабочей полосе";
  t.record = "Запись";
  t.lag = "Интервал корреляции M, корреляционное окно";
  t.latency = "Кажущееся запаздывание";
  t.motionShare = "Доля дисперсии, объяснённая движением";
  t.checks = "Контроль (СКО выборки, СКО по Уэлчу)";
  t.drift = "Доля низкочастотного дрейфа";
  t.hfNoise = "Доля высокочастотного шума";
  t.flags = "Признаки";
  t.peaks = "Пики погрешности";
  t.linearity = "Линейность (этап 1): коэффициент передачи K(T, A)";
  t.linearityHeaders = "T, с|A, град|K|U(K)|фаза, град|U(φ), град|ост., град|КНИ|годен|решение";
  t.linearityNote =
      "U(K), U(φ): расширенные неопределённости U = k u при k = 2 (около 95 %; JCGM 100:2008), "
      "по ковариации оценок метода наименьших квадратов для синусоид эталона и прибора и спектрам "
      "их остатков на данном периоде; «—», если для точки они не сохранены. Точка годна, если "
      "|K − 1| не превышает допуск; решение по защищённой приёмке (защитная полоса w = U): «да», "
      "если |K − 1| + U не превышает допуск, «нет», если его превышает |K − 1| − U, иначе «не "
      "решено» (заключение невозможно).";
  t.noStatement = "не решено";
  t.linearitySummary = "Среднее K = %1 ± %2 (допуск ±%3): %4";
  t.yes = "да";
  t.no = "нет";
  t.diagnostics = "Диагностика";
  t.relateOnly = "Результаты относятся только к испытанному объекту.";
  t.external = "Результаты внешних поставщиков в протоколе не использованы.";
  t.externalImported =
      "Обработаны записи, представленные в виде файлов, а не записанные на стенде лаборатории: %1.";
  t.decisionRule =
      "Правило принятия решения (ISO/IEC 17025:2017 7.8.6; ILAC-G8:09/2019, защищённая приёмка с "
      "защитной полосой w = U): объект соответствует, если σ + U не превышает установленный допуск "
      "T, "
      "где U — расширенная неопределённость σ (JCGM 100:2008) с коэффициентом охвата k для "
      "вероятности около 95 %; не соответствует, если σ − U превышает T; иначе заключение о "
      "соответствии невозможно.";
  t.conforms = "СООТВЕТСТВУЕТ: σ = %1° при U = %2° (k = %3); σ + U не превышает T = %4°.";
  t.notConforms = "НЕ СООТВЕТСТВУЕТ: σ = %1° превышает T = %4° более чем на U = %2° (k = %3).";
  t.inconclusive =
      "ЗАКЛЮЧЕНИЕ О СООТВЕТСТВИИ НЕВОЗМОЖНО: T = %4° лежит в пределах σ ± U = %1° ± %2° (k = %3).";
  t.expanded = "Расширенная неопределённость σ (JCGM 100:2008)";
  t.expandedValue = "U = %1, k = %2 (ν_eff = %3), u_c = %4";
  t.runIncomplete = "Динамический прогон не завершён: заключение о соответствии не делается.";
  t.noTolerance = "Допуск для объекта не установлен: заключение о соответствии не делается.";
  t.linearityFailed = "НЕ СООТВЕТСТВУЕТ: этап линейности не пройден, канал нелинеен.";
  t.noLinearity = "Этап линейности (этап 1 методики) в сеансе не записан.";
  t.runStatus = "Динамический прогон завершён со статусом %1: %2.";
  t.noProgram = "Программа стенда с гармониками не записана: целевой спектр показать нельзя.";
  t.revision =
      "Результаты взяты из редакции обработки %1 (%2); исходная редакция сохранена в сеансе.";
  t.integrity = "Файл сеанса сообщает о нарушениях целостности: %1.";
  t.noDynamic = "Результат определения динамической погрешности в сеансе отсутствует.";
  t.none = "Нет.";
  t.authorisedBy = "Утвердил";
  t.signedWith =
      "Протокол подписан электронной подписью (встроенная подпись PDF, CMS, SHA-256) сертификатом: "
      "%1.";
  t.testCertificate =
      "ВНИМАНИЕ: подписано САМОПОДПИСАННЫМ ТЕСТОВЫМ СЕРТИФИКАТОМ, который не выдан лаборатории "
      "удостоверяющим центром. Подпись подтверждает неизменность документа, но не его издателя.";
  t.notSigned = "Протокол не подписан электронной подписью.";
  t.psdTitle = "Спектральная плотность мощности погрешности G(f)";
  t.frequency = "Частота, Гц";
  t.psdUnit = "G, град²/Гц";
  t.amplitudeTitle = "Амплитудные спектры: целевой (программа) и воспроизведённый (стенд)";
  t.amplitudeUnit = "Амплитуда, град";
  t.target = "целевой";
  t.reproduced = "воспроизведённый";
  t.band = "рабочая полоса";
  return t;
}

}  // namespace

const ProtocolTexts& protocolTexts(Language language) {
  static const ProtocolTexts en = english(), ru = russian();
  return language == Language::Russian ? ru : en;
}

std::optional<Language> parseLanguage(const QString& code) {
  if (code == QLatin1String("en")) return Language::English;
  if (code == QLatin1String("ru")) return Language::Russian;
  return std::nullopt;
}

QString languageCode(Language language) {
  return language == Language::Russian ? QStringLiteral("ru") : QStringLiteral("en");
}

}  // namespace rb::report
