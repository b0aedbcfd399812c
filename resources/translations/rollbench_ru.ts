<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="ru" sourcelanguage="en">
<context>
    <name>rb::hw::AngleSensor</name>
    <message>
        <location filename="../../hardware/drivers/angle_sensor.cpp" line="+18"/>
        <source>frames</source>
        <translation>кадры</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 %2 sentences</source>
        <translation>сообщений %2: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 %2</source>
        <translation>%2: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 bad frames</source>
        <translation>ошибочных кадров: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 good frames</source>
        <translation>верных кадров: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nothing</source>
        <translation>ничего</translation>
    </message>
</context>
<context>
    <name>rb::hw::RecorderWorker</name>
    <message>
        <location filename="../../hardware/recorder/recorder_health.cpp" line="+32"/>
        <source>RUN sent at %1 s of the recording</source>
        <translation>команда RUN отправлена на %1 с записи</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>no accepted sensor frame within %1 s: expected %2; received %3</source>
        <translation>за %1 с не принято ни одного кадра датчика: ожидалось: %2; получено: %3</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>no stand feedback within %1 s of FEED</source>
        <translation>нет обратной связи стенда в течение %1 с после FEED</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>no sensor frame for %1 s</source>
        <translation>нет кадров датчика в течение %1 с</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>no stand feedback for %1 s</source>
        <translation>нет обратной связи стенда в течение %1 с</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 bad frames of %2</source>
        <translation>ошибочных кадров: %1 из %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>flat-lined sensor: its output has stayed at %1° for %2 s while the stand moved through %3°; the record of this run is worthless</source>
        <translation>выход датчика застыл: он оставался на %1° в течение %2 с, пока стенд прошёл %3°; запись этого прогона непригодна</translation>
    </message>
    <message>
        <location filename="../../hardware/recorder/recorder_stop.cpp" line="+29"/>
        <source>planned end of the program: %1</source>
        <translation>плановое окончание программы: %1</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>%1 (the stand did not confirm the emergency stop)</source>
        <translation>%1 (стенд не подтвердил аварийную остановку)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the stand did not report STOPPING within %1 s of STOP</source>
        <translation>стенд не сообщил о состоянии STOPPING в течение %1 с после STOP</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the stand did not reach rest within the stop ramp + %1 s</source>
        <translation>стенд не остановился за время плавного останова + %1 с</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: ESTOP</source>
        <translation>%1: ESTOP</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1; %2: emergency stop</source>
        <translation>%1; %2: аварийная остановка</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>no device data was recorded</source>
        <translation>данные испытуемого изделия не записаны</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no stand feedback was recorded</source>
        <translation>обратная связь стенда не записана</translation>
    </message>
    <message>
        <location filename="../../hardware/recorder/recorder_worker.cpp" line="+31"/>
        <source>the recorder was closed during the test: emergency stop</source>
        <translation>регистратор закрыт во время испытания: аварийный останов</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the recorder was closed during the test</source>
        <translation>регистратор закрыт во время испытания</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>stand link lost: %1</source>
        <translation>потеряна связь со стендом: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>sensor link lost: %1</source>
        <translation>потеряна связь с датчиком: %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>a late reply to %1 was ignored: %2</source>
        <translation>запоздалый ответ на %1 проигнорирован: %2</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>both streams are live after %1 s</source>
        <translation>оба потока данных поступают через %1 с</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>feedback lines lost: %1</source>
        <translation>потеряно строк обратной связи: %1</translation>
    </message>
    <message>
        <location filename="../../hardware/recorder/recorder_alarms.cpp" line="+21"/>
        <source>reversed sensor: over the last %1 s its output ran against the stand&apos;s angle (correlation %2) while the stand moved through %3°; check the sensor&apos;s sign and axis mapping; the record of this run is worthless</source>
        <translation>датчик в обратном знаке: за последние %1 с его показания шли против угла стенда (корреляция %2), пока стенд проходил %3°; проверьте знак и назначение осей датчика; запись этого прогона непригодна</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the sensor does not follow the stand: over the last %1 s its output explains %2 % of the stand&apos;s motion (at the best lag, %3 s; the alarm is below %4 %) while the stand moved through %5°; the sensor may be on the wrong axis, detached or wrongly mapped; the record of this run is worthless</source>
        <translation>датчик не следует за стендом: за последние %1 с его показания объясняют %2 % движения стенда (при наилучшем сдвиге %3 с; тревога — ниже %4 %), пока стенд проходил %5°; датчик может быть на другой оси, откреплён или неверно назначен; запись этого прогона непригодна</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>gross tracking error: over the last %1 s the stand&apos;s angle departed from its program by %2 % of the program&apos;s RMS (%3° against %4°; the run stops above %5 %); the stand is not reproducing its program and the record of this run is worthless</source>
        <translation>грубая ошибка отработки: за последние %1 с угол стенда отклонился от программы на %2 % СКЗ программы (%3° при %4°; прогон останавливается выше %5 %); стенд не воспроизводит программу, запись этого прогона непригодна</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>tracking error: over the last %1 s the stand&apos;s angle departed from its program by %2 % of the program&apos;s RMS (%3° against %4°; a warning above %5 %)</source>
        <translation>ошибка отработки: за последние %1 с угол стенда отклонился от программы на %2 % СКЗ программы (%3° при %4°; предупреждение выше %5 %)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>nearing a stand limit: the stand&apos;s angle reached %1°, %2 % of its limit of %3°</source>
        <translation>стенд у предела: угол стенда достиг %1°, это %2 % предела %3°</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>nearing a stand limit: the stand&apos;s rate reached %1°/s, %2 % of its limit of %3°/s</source>
        <translation>стенд у предела: скорость стенда достигла %1°/с, это %2 % предела %3°/с</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>nearing a stand limit: the stand&apos;s acceleration reached %1°/s², %2 % of its limit of %3°/s²</source>
        <translation>стенд у предела: ускорение стенда достигло %1°/с², это %2 % предела %3°/с²</translation>
    </message>
</context>
<context>
    <name>rb::hw::SerialSensor</name>
    <message>
        <location filename="../../hardware/drivers/serial_sensor.cpp" line="+118"/>
        <source>serial error</source>
        <translation>ошибка последовательного порта</translation>
    </message>
</context>
<context>
    <name>rb::hw::SerialStand</name>
    <message>
        <location filename="../../hardware/drivers/serial_stand.cpp" line="+88"/>
        <source>the stand answered LIM? with &apos;%1&apos;</source>
        <translation>стенд ответил на LIM? строкой «%1»</translation>
    </message>
    <message>
        <location line="+73"/>
        <source>program refused: %1</source>
        <translation>программа отклонена: %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>program uploaded</source>
        <translation>программа загружена</translation>
    </message>
    <message>
        <location line="+146"/>
        <source>no reply to %1</source>
        <translation>нет ответа на %1</translation>
    </message>
</context>
<context>
    <name>rb::hw::SessionStoreWorker</name>
    <message>
        <location filename="../../hardware/recorder/session_store_worker.cpp" line="+47"/>
        <location line="+169"/>
        <source>The session file failed while %1: %2</source>
        <translation>Сбой файла сеанса при операции «%1»: %2</translation>
    </message>
    <message>
        <location line="-153"/>
        <source>creating it</source>
        <translation>создание файла</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>storing the test&apos;s details</source>
        <translation>запись сведений об испытании</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>starting a run</source>
        <translation>начало прогона</translation>
    </message>
    <message>
        <location line="+18"/>
        <location line="+29"/>
        <source>recording samples</source>
        <translation>запись отсчётов</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>writing the audit trail</source>
        <translation>запись журнала аудита</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>a fault was injected</source>
        <translation>внесена имитация неисправности</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>storing an analysis</source>
        <translation>запись результата анализа</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>closing it</source>
        <translation>закрытие файла</translation>
    </message>
</context>
<context>
    <name>rb::hw::Settings</name>
    <message>
        <location filename="../../hardware/drivers/settings.cpp" line="+49"/>
        <source>%1 must be greater than 0.</source>
        <translation>%1 должно быть больше 0.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 must not be negative.</source>
        <translation>%1 не может быть отрицательным.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 must not be 0.</source>
        <translation>%1 не может быть равно 0.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1 is not a number.</source>
        <translation>%1 — не число.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 must be between %2 and %3.</source>
        <translation>%1 должно быть в пределах от %2 до %3.</translation>
    </message>
    <message>
        <location filename="../../hardware/drivers/sensor_settings.cpp" line="+20"/>
        <source>Output format</source>
        <translation>Формат вывода</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>docs/sensor-formats.md</source>
        <translation>docs/sensor-formats.md</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Swap roll and pitch</source>
        <translation>Поменять крен и дифферент</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>sensor mounted turned by 90 deg</source>
        <translation>датчик установлен с поворотом на 90°</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Invert roll</source>
        <translation>Инвертировать крен</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>sensor mounted facing aft</source>
        <translation>датчик установлен лицом в корму</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Invert pitch</source>
        <translation>Инвертировать дифферент</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Roll mounting offset</source>
        <translation>Поправка установки по крену</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+9"/>
        <location filename="../../hardware/drivers/sim_sensor.cpp" line="+94"/>
        <location line="+29"/>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="+77"/>
        <location line="+18"/>
        <source>deg</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>subtracted from roll</source>
        <translation>вычитается из крена</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pitch mounting offset</source>
        <translation>Поправка установки по дифференту</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>subtracted from pitch</source>
        <translation>вычитается из дифферента</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Require NMEA checksums</source>
        <translation>Требовать контрольные суммы NMEA</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>ASCII separator</source>
        <translation>Разделитель ASCII</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>ASCII roll column</source>
        <translation>Столбец крена ASCII</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>0-based</source>
        <translation>с нуля</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ASCII pitch column</source>
        <translation>Столбец дифферента ASCII</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>-1: none</source>
        <translation>-1: нет</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ASCII scale to degrees</source>
        <translation>Масштаб ASCII в градусы</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>XDR roll transducer</source>
        <translation>Датчик крена в XDR</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+9"/>
        <source>names separated by |</source>
        <translation>имена через |</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>XDR pitch transducer</source>
        <translation>Датчик дифферента в XDR</translation>
    </message>
    <message>
        <location filename="../../hardware/drivers/serial_sensor.cpp" line="-98"/>
        <location filename="../../hardware/drivers/serial_stand.cpp" line="-279"/>
        <source>Serial port</source>
        <translation>Последовательный порт</translation>
    </message>
    <message>
        <location line="+3"/>
        <location filename="../../hardware/drivers/serial_stand.cpp" line="+3"/>
        <source>Baud rate</source>
        <translation>Скорость обмена</translation>
    </message>
    <message>
        <location line="+4"/>
        <location filename="../../hardware/drivers/serial_stand.cpp" line="+4"/>
        <source>bit/s</source>
        <translation>бит/с</translation>
    </message>
    <message>
        <location line="+5"/>
        <location filename="../../hardware/drivers/sim_sensor.cpp" line="-81"/>
        <source>Output rate</source>
        <translation>Частота вывода</translation>
    </message>
    <message>
        <location line="+4"/>
        <location filename="../../hardware/drivers/sim_sensor.cpp" line="+4"/>
        <location line="+28"/>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="-36"/>
        <location line="+63"/>
        <location line="+9"/>
        <source>Hz</source>
        <translation>Гц</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the rate the sensor is set to (dejitter)</source>
        <translation>частота, на которую настроен датчик (для устранения дрожания)</translation>
    </message>
    <message>
        <location filename="../../hardware/drivers/serial_stand.cpp" line="+6"/>
        <source>Reply timeout</source>
        <translation>Тайм-аут ответа</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>ms</source>
        <translation>мс</translation>
    </message>
    <message>
        <location filename="../../hardware/drivers/sim_sensor.cpp" line="-45"/>
        <source>Preset</source>
        <translation>Предустановка</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the values below override it when set</source>
        <translation>заданные ниже значения её переопределяют</translation>
    </message>
    <message>
        <location line="+2"/>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="-85"/>
        <source>Time compression</source>
        <translation>Сжатие времени</translation>
    </message>
    <message>
        <location line="+4"/>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="+4"/>
        <source>x</source>
        <translation>×</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Gain</source>
        <translation>Коэффициент передачи</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Lag order</source>
        <translation>Порядок инерционного звена</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Bandwidth</source>
        <translation>Полоса пропускания</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Latency</source>
        <translation>Запаздывание</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+58"/>
        <location line="+11"/>
        <location line="+11"/>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="+36"/>
        <location line="+54"/>
        <source>s</source>
        <translation>с</translation>
    </message>
    <message>
        <location line="-74"/>
        <source>White noise</source>
        <translation>Белый шум</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>sigma per sample</source>
        <translation>СКО на отсчёт</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Bias drift</source>
        <translation>Дрейф смещения</translation>
    </message>
    <message>
        <location line="+4"/>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="-36"/>
        <source>deg/s</source>
        <translation>°/с</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Bias random walk</source>
        <translation>Случайное блуждание смещения</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>deg/sqrt(s)</source>
        <translation>°/√с</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Resolution</source>
        <translation>Разрешение</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Noise seed</source>
        <translation>Зерно шума</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>HRM interval</source>
        <translation>Интервал HRM</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>an HRM sentence (heel, roll period, roll amplitudes) this often; 0: none</source>
        <translation>предложение HRM (крен, период и амплитуды качки) с этим интервалом; 0: нет</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Freeze the output at</source>
        <translation>Заморозить выход на</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>seconds after the sensor opens; &lt; 0: never</source>
        <translation>секунд после открытия датчика; &lt; 0: никогда</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Reverse the output&apos;s sign at</source>
        <translation>Обратить знак выхода на</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>seconds after the sensor opens; &lt; 0: never (a sensor mounted the wrong way round)</source>
        <translation>секунд после открытия датчика; &lt; 0: никогда (датчик, установленный задом наперёд)</translation>
    </message>
    <message>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="-51"/>
        <source>device seconds per host second</source>
        <translation>секунд устройства на секунду компьютера</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Servo bandwidth</source>
        <translation>Полоса сервопривода</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Servo damping</source>
        <translation>Демпфирование сервопривода</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Encoder step</source>
        <translation>Шаг энкодера</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Controlled stop ramp</source>
        <translation>Рампа управляемой остановки</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Angle limit</source>
        <translation>Предел угла</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Rate limit</source>
        <translation>Предел скорости</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Acceleration limit</source>
        <translation>Предел ускорения</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>deg/s^2</source>
        <translation>°/с²</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Lowest frequency</source>
        <translation>Нижняя частота</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Highest frequency</source>
        <translation>Верхняя частота</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Inject a drive fault at</source>
        <translation>Вызвать отказ привода на</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>run time; &lt; 0: never</source>
        <translation>время прогона; &lt; 0: никогда</translation>
    </message>
</context>
<context>
    <name>rb::hw::SimSensor</name>
    <message>
        <location filename="../../hardware/drivers/sim_sensor.cpp" line="+32"/>
        <source>ideal sensor</source>
        <translation>идеальный датчик</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>inclinometer</source>
        <translation>инклинометр</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>paper-inclinometer</source>
        <translation>инклинометр из статьи</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>inclinometer, HRM roll period 3 % long</source>
        <translation>инклинометр, период качки в HRM на 3 % больше</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>inclinometer, HRM roll amplitudes 15 % large</source>
        <translation>инклинометр, амплитуды качки в HRM на 15 % больше</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MEMS gyro vertical</source>
        <translation>МЭМС-гировертикаль</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>motion reference unit</source>
        <translation>датчик параметров движения (MRU)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>simulated %1 (%2, %3 Hz)</source>
        <translation>симулятор: %1 (%2, %3 Гц)</translation>
    </message>
</context>
<context>
    <name>rb::hw::SimStand</name>
    <message>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="+7"/>
        <source>simulated stand (speed %1)</source>
        <translation>симулятор стенда (ускорение %1)</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>program refused: %1</source>
        <translation>программа отклонена: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>program uploaded</source>
        <translation>программа загружена</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>RUN: not connected</source>
        <translation>RUN: нет соединения</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>RUN: %1</source>
        <translation>RUN: %1</translation>
    </message>
</context>
<context>
    <name>rb::hw::StopSignals</name>
    <message>
        <location filename="../../hardware/recorder/stop_signals.cpp" line="+69"/>
        <source>stopped by %1</source>
        <translation>остановлено по сигналу %1</translation>
    </message>
</context>
<context>
    <name>rb::hw::TestLifecycle</name>
    <message>
        <location filename="../../hardware/recorder/test_lifecycle.cpp" line="+39"/>
        <source>another run is live: %1</source>
        <translation>уже идёт другой прогон: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the test&apos;s session is not open</source>
        <translation>сеанс испытания не открыт</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the test&apos;s session file has failed</source>
        <translation>сбой файла сеанса испытания</translation>
    </message>
</context>
<context>
    <name>rb::report</name>
    <message>
        <location filename="../../core/report/evidence_check.cpp" line="+39"/>
        <source>the session&apos;s data differs from the data this protocol was computed from</source>
        <translation>данные сеанса отличаются от данных, по которым составлен этот протокол</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>the session&apos;s data differs from the data this protocol was computed from: it is another session (%1; the protocol names %2)</source>
        <translation>данные сеанса отличаются от данных, по которым рассчитан этот протокол: это другой сеанс (%1; в протоколе указан %2)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the session&apos;s data differs from the data this protocol was computed from (content digest %1, the protocol states %2)</source>
        <translation>данные сеанса отличаются от данных, по которым рассчитан этот протокол (дайджест содержимого %1, в протоколе указан %2)</translation>
    </message>
    <message>
        <location filename="../../core/report/sign_verify.cpp" line="+88"/>
        <source>self-signed test certificate: identity not established</source>
        <translation>самоподписанный тестовый сертификат: личность подписавшего не установлена</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>trusted by the lab&apos;s NSS database</source>
        <translation>доверенный в базе NSS лаборатории</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not trusted by the lab&apos;s NSS database (%1)</source>
        <translation>не доверенный в базе NSS лаборатории (%1)</translation>
    </message>
    <message>
        <location filename="../../core/report/session_signature.cpp" line="+88"/>
        <source>the data differs from the data that was signed (content digest now %1, signed %2)</source>
        <translation>данные отличаются от подписанных (дайджест содержимого сейчас %1, при подписании %2)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>no NSS database at %1 to check the signature against</source>
        <translation>нет базы NSS в %1 для проверки подписи</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the signer&apos;s certificate is not trusted by the NSS database %1</source>
        <translation>сертификат подписавшего не является доверенным в базе NSS %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the CMS signature does not hold (NSS: %1)</source>
        <translation>подпись CMS недействительна (NSS: %1)</translation>
    </message>
</context>
<context>
    <name>rb::report::ProtocolTextSource</name>
    <message>
        <location filename="../../core/report/protocol_texts.cpp" line="+38"/>
        <source>Test report: dynamic error of a navigation sensor under ship roll motion</source>
        <translation>Протокол испытаний: динамическая погрешность навигационного датчика при качке судна</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Protocol</source>
        <translation>Протокол</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Page %1 of %2</source>
        <translation>Страница %1 из %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>End of report</source>
        <translation>Конец протокола</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Amended protocol: it replaces protocol %1. Reason: %2</source>
        <translation>Изменённый протокол: заменяет протокол %1. Причина: %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ISO/IEC 17025:2017 7.8.2.1</source>
        <translation>ISO/IEC 17025:2017 7.8.2.1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1. Laboratory</source>
        <translation>1. Лаборатория</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>2. Customer</source>
        <translation>2. Заказчик</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>3. Item tested</source>
        <translation>3. Объект испытаний</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>4. Dates and sampling</source>
        <translation>4. Даты и отбор образцов</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>5. Method and conditions</source>
        <translation>5. Методика и условия</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>6. Results</source>
        <translation>6. Результаты</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>7. Deviations from the method</source>
        <translation>7. Отступления от методики</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>8. Decision rule and statement of conformity</source>
        <translation>8. Правило принятия решения и заключение о соответствии</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>9. Authorisation</source>
        <translation>9. Утверждение</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Name</source>
        <translation>Наименование</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Address</source>
        <translation>Адрес</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Contact</source>
        <translation>Контакты</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Location of the work</source>
        <translation>Место проведения работ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not stated</source>
        <translation>не указано</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Type</source>
        <translation>Тип</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Model</source>
        <translation>Модель</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Manufacturer</source>
        <translation>Изготовитель</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Serial number</source>
        <translation>Заводской номер</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Firmware</source>
        <translation>Версия ПО прибора</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Description</source>
        <translation>Описание</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Condition on receipt</source>
        <translation>Состояние при поступлении</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Date received</source>
        <translation>Дата поступления</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Date(s) tested</source>
        <translation>Дата(ы) испытаний</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Date of issue</source>
        <translation>Дата выпуска</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sampling</source>
        <translation>Отбор образцов</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not applicable: the item was submitted by the customer; the laboratory did no sampling.</source>
        <translation>Не применимо: объект представлен заказчиком; лаборатория отбор образцов не проводила.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Method</source>
        <translation>Методика</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dynamic error by the correlation and spectral method of D. G. Gryazin and O. O. Belova, &quot;Experimental method for estimating the dynamic error of devices and sensors under their operating conditions&quot;, Sci. Tech. J. Inf. Technol. Mech. Opt. 23(3), 2023, 652–658, doi:10.17586/2226-1494-2023-23-3-652-658.</source>
        <translation>Динамическая погрешность определена корреляционно-спектральным методом Д. Г. Грязина и О. О. Беловой: «Экспериментальный метод оценки динамической погрешности приборов и датчиков в условиях их эксплуатации», Научно-технический вестник информационных технологий, механики и оптики, 23(3), 2023, с. 652–658, doi:10.17586/2226-1494-2023-23-3-652-658.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Software</source>
        <translation>Программное обеспечение</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Analysis parameters</source>
        <translation>Параметры обработки</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Motion stand</source>
        <translation>Стенд</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stand calibration</source>
        <translation>Калибровка стенда</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reference angle standard uncertainty</source>
        <translation>Стандартная неопределённость опорного угла</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Environment</source>
        <translation>Условия окружающей среды</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Test profile</source>
        <translation>Программа испытаний</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Operator</source>
        <translation>Оператор</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dynamic error (stage 2)</source>
        <translation>Динамическая погрешность (этап 2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dynamic error RMS σ</source>
        <translation>СКО динамической погрешности σ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>95 % confidence interval of σ</source>
        <translation>95 % доверительный интервал σ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Equivalent degrees of freedom</source>
        <translation>Эквивалентное число степеней свободы</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bias (static error, removed)</source>
        <translation>Систематическая составляющая (исключена)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>expanded uncertainty U (k = 2)</source>
        <translation>расширенная неопределённость U (k = 2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Offset at rest</source>
        <translation>Смещение в покое</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 over %2 s of rest; U (k = 2) = %3</source>
        <translation>%1 по %2 с покоя; U (k = 2) = %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dynamic bias b (in motion minus at rest)</source>
        <translation>Динамическая систематическая погрешность b (в движении минус в покое)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Total error √(b² + σ²)</source>
        <translation>Полная погрешность √(b² + σ²)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS in the working band</source>
        <translation>СКО в рабочей полосе</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Record</source>
        <translation>Запись</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Correlation interval M, lag window</source>
        <translation>Интервал корреляции M, корреляционное окно</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Apparent latency</source>
        <translation>Кажущееся запаздывание</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Share of the variance explained by the motion</source>
        <translation>Доля дисперсии, объяснённая движением</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cross-checks (sample RMS, Welch RMS)</source>
        <translation>Контроль (СКО выборки, СКО по Уэлчу)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Low-frequency drift share</source>
        <translation>Доля низкочастотного дрейфа</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>High-frequency noise share</source>
        <translation>Доля высокочастотного шума</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flags</source>
        <translation>Признаки</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Error peaks</source>
        <translation>Пики погрешности</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Linearity (stage 1): gain K(T, A)</source>
        <translation>Линейность (этап 1): коэффициент передачи K(T, A)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>T, s|A, deg|K|U(K)|phase, deg|U(φ), deg|resid., deg|THD|pass|decision</source>
        <translation>T, с|A, град|K|U(K)|фаза, град|U(φ), град|ост., град|КНИ|годен|решение</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>U(K), U(φ): expanded uncertainties U = k u with k = 2 (about 95 %; JCGM 100:2008), from the least-squares covariance of the sine fits of reference and device and the residuals&apos; spectra at the period; — where the stored point carries none. A point passes when |K − 1| does not exceed the tolerance; its decision by guarded acceptance (guard band w = U) is yes when |K − 1| + U does not exceed it, no when |K − 1| − U does, otherwise undecided (no statement possible).</source>
        <translation>U(K), U(φ): расширенные неопределённости U = k u при k = 2 (около 95 %; JCGM 100:2008), по ковариации оценок метода наименьших квадратов для синусоид эталона и прибора и спектрам их остатков на данном периоде; «—», если для точки они не сохранены. Точка годна, если |K − 1| не превышает допуск; решение по защищённой приёмке (защитная полоса w = U): «да», если |K − 1| + U не превышает допуск, «нет», если его превышает |K − 1| − U, иначе «не решено» (заключение невозможно).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>undecided</source>
        <translation>не решено</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mean K = %1 ± %2 (tolerance ±%3): %4</source>
        <translation>Среднее K = %1 ± %2 (допуск ±%3): %4</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>yes</source>
        <translation>да</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no</source>
        <translation>нет</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Diagnostics</source>
        <translation>Диагностика</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor noise at rest</source>
        <translation>Шум датчика в покое</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 samples at %2 Hz (%3 s), the stand held still at 0°</source>
        <translation>%1 отсчётов при %2 Гц (%3 с), стенд неподвижен в 0°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>White angle noise N</source>
        <translation>Белый шум угла N</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bias instability B</source>
        <translation>Нестабильность смещения B</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (lowest deviation at τ = %2 s)</source>
        <translation>%1 (наименьшее отклонение при τ = %2 с)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random walk K</source>
        <translation>Случайное блуждание K</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lowest Allan deviation</source>
        <translation>Наименьшее отклонение Аллана</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1° at τ = %2 s</source>
        <translation>%1° при τ = %2 с</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor drift in the budget of σ</source>
        <translation>Дрейф датчика в бюджете σ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>u = %1° (the Allan deviation at τ = T/2 = %2 s)</source>
        <translation>u = %1° (отклонение Аллана при τ = T/2 = %2 с)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not supported by the data</source>
        <translation>данные не позволяют оценить</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Overlapping Allan deviation of the angle at rest</source>
        <translation>Перекрывающееся отклонение Аллана угла в покое</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>τ, s</source>
        <translation>τ, с</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ(τ), deg</source>
        <translation>σ(τ), °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ(τ)</source>
        <translation>σ(τ)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The angle recorded at rest is treated as frequency-like data; its overlapping Allan deviation over octave τ (NIST SP 1065, Riley 2008) is fitted with the model σ²(τ) = N²/τ + (2 ln 2/π) B² + K² τ/3 (IEEE Std 952-1997 annex C; IEEE Std 1554-2005). The analysis of σ removes the mean error of its record, so the sensor&apos;s wander within a record of length T enters the budget of σ as the Allan deviation at τ = T/2.</source>
        <translation>Угол, записанный в покое, обрабатывается как данные частотного типа; его перекрывающееся отклонение Аллана по октавным τ (NIST SP 1065, Riley 2008) аппроксимируется моделью σ²(τ) = N²/τ + (2 ln 2/π) B² + K² τ/3 (IEEE Std 952-1997, приложение C; IEEE Std 1554-2005). Анализ σ исключает среднюю погрешность своей записи, поэтому блуждание датчика в пределах записи длительностью T входит в бюджет σ как отклонение Аллана при τ = T/2.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The results relate only to the item tested.</source>
        <translation>Результаты относятся только к испытанному объекту.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No results in this protocol come from external providers.</source>
        <translation>Результаты внешних поставщиков в протоколе не использованы.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The records analysed were supplied as files and not recorded on this laboratory&apos;s stand: %1.</source>
        <translation>Обработаны записи, представленные в виде файлов, а не записанные на стенде лаборатории: %1.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Decision rule (ISO/IEC 17025:2017 7.8.6; ILAC-G8:09/2019, guarded acceptance with guard band w = U): the item conforms when σ + U does not exceed the specified tolerance T, U being the expanded uncertainty of σ (JCGM 100:2008) with coverage factor k for about 95 %; it does not conform when σ − U exceeds T; otherwise no statement of conformity is possible.</source>
        <translation>Правило принятия решения (ISO/IEC 17025:2017 7.8.6; ILAC-G8:09/2019, защищённая приёмка с защитной полосой w = U): объект соответствует, если σ + U не превышает установленный допуск T, где U — расширенная неопределённость σ (JCGM 100:2008) с коэффициентом охвата k для вероятности около 95 %; не соответствует, если σ − U превышает T; иначе заключение о соответствии невозможно.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>CONFORMS: σ = %1° with U = %2° (k = %3); σ + U does not exceed T = %4°.</source>
        <translation>СООТВЕТСТВУЕТ: σ = %1° при U = %2° (k = %3); σ + U не превышает T = %4°.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>DOES NOT CONFORM: σ = %1° exceeds T = %4° by more than U = %2° (k = %3).</source>
        <translation>НЕ СООТВЕТСТВУЕТ: σ = %1° превышает T = %4° более чем на U = %2° (k = %3).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>NO STATEMENT OF CONFORMITY: T = %4° lies within σ ± U = %1° ± %2° (k = %3).</source>
        <translation>ЗАКЛЮЧЕНИЕ О СООТВЕТСТВИИ НЕВОЗМОЖНО: T = %4° лежит в пределах σ ± U = %1° ± %2° (k = %3).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Expanded uncertainty of σ (JCGM 100:2008)</source>
        <translation>Расширенная неопределённость σ (JCGM 100:2008)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>U = %1, k = %2 (ν_eff = %3), u_c = %4</source>
        <translation>U = %1, k = %2 (ν_eff = %3), u_c = %4</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The dynamic run did not complete: no statement of conformity is made.</source>
        <translation>Динамический прогон не завершён: заключение о соответствии не делается.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No tolerance is specified for the item: no statement of conformity is made.</source>
        <translation>Допуск для объекта не установлен: заключение о соответствии не делается.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>DOES NOT CONFORM: the linearity stage failed, so the channel is not linear.</source>
        <translation>НЕ СООТВЕТСТВУЕТ: этап линейности не пройден, канал нелинеен.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No linearity stage (stage 1 of the method) is recorded in the session.</source>
        <translation>Этап линейности (этап 1 методики) в сеансе не записан.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The dynamic run ended as %1: %2.</source>
        <translation>Динамический прогон завершён со статусом %1: %2.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No stand program with harmonics is recorded: the target spectrum cannot be shown.</source>
        <translation>Программа стенда с гармониками не записана: целевой спектр показать нельзя.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The results are from analysis revision %1 (%2); the original revision is kept in the session.</source>
        <translation>Результаты взяты из редакции обработки %1 (%2); исходная редакция сохранена в сеансе.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The session file reports integrity issues: %1.</source>
        <translation>Файл сеанса сообщает о нарушениях целостности: %1.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No dynamic-error result is recorded in the session.</source>
        <translation>Результат определения динамической погрешности в сеансе отсутствует.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>None.</source>
        <translation>Нет.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Authorised by</source>
        <translation>Утвердил</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>This protocol is signed electronically (embedded PDF signature, CMS, SHA-256) with the certificate: %1.</source>
        <translation>Протокол подписан электронной подписью (встроенная подпись PDF, CMS, SHA-256) сертификатом: %1.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>WARNING: signed with a SELF-SIGNED TEST CERTIFICATE that no certification authority issued to the laboratory. The signature shows that the document is unchanged, not who issued it.</source>
        <translation>ВНИМАНИЕ: подписано САМОПОДПИСАННЫМ ТЕСТОВЫМ СЕРТИФИКАТОМ, который не выдан лаборатории удостоверяющим центром. Подпись подтверждает неизменность документа, но не его издателя.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>This protocol is not signed electronically.</source>
        <translation>Протокол не подписан электронной подписью.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Error power spectral density G(f)</source>
        <translation>Спектральная плотность мощности погрешности G(f)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frequency, Hz</source>
        <translation>Частота, Гц</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>G, deg²/Hz</source>
        <translation>G, град²/Гц</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Amplitude spectra: target (program) and reproduced (stand)</source>
        <translation>Амплитудные спектры: целевой (программа) и воспроизведённый (стенд)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Amplitude, deg</source>
        <translation>Амплитуда, град</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>target</source>
        <translation>целевой</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>reproduced</source>
        <translation>воспроизведённый</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>working band</source>
        <translation>рабочая полоса</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frequency response H(f) = G_xy / G_xx of the sensor: gain where coherent, and coherence</source>
        <translation>Частотная характеристика датчика H(f) = G_xy / G_xx: усиление там, где есть когерентность, и когерентность</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>|H|, γ²</source>
        <translation>|H|, γ²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>gain |H|</source>
        <translation>усиление |H|</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>coherence γ²</source>
        <translation>когерентность γ²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Phase of H(f) where coherent (a lag shows as a falling line)</source>
        <translation>Фаза H(f) в полосе когерентности (запаздывание видно как спадающая прямая)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Phase, deg</source>
        <translation>Фаза, град</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>phase of H</source>
        <translation>фаза H</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>10. Technical records</source>
        <translation>10. Технические записи</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The results were computed from the session below. The SHA-256 content digest covers every sample, the runs and their programs, the metadata and the analyses up to the one named (docs/session-format.md).</source>
        <translation>Результаты вычислены из данных сеанса, указанного ниже. Дайджест SHA-256 охватывает все отсчёты, прогоны и их программы, метаданные и анализы до указанного включительно (docs/session-format.md).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Session id</source>
        <translation>Идентификатор сеанса</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session file</source>
        <translation>Файл сеанса</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Content digest (SHA-256)</source>
        <translation>Дайджест содержимого (SHA-256)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Covers analyses</source>
        <translation>Охватывает анализы</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Analyses reported</source>
        <translation>Представленные анализы</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>dynamic</source>
        <translation>динамический</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>linearity</source>
        <translation>линейность</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>none</source>
        <translation>нет</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Check: rollbench-cli verify PROTOCOL.pdf --session FILE.rbsession</source>
        <translation>Проверка: rollbench-cli verify ПРОТОКОЛ.pdf --session ФАЙЛ.rbsession</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: run %2, revision %3 (analysis %4)</source>
        <translation>%1: прогон %2, редакция %3 (анализ %4)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 samples, %2 Hz, %3 s</source>
        <translation>%1 отсчётов, %2 Гц, %3 с</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (%2–%3 Hz)</source>
        <translation>%1 (%2–%3 Гц)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 s (%2), %3</source>
        <translation>%1 с (%2), %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 s</source>
        <translation>%1 с</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 Hz (%2 %)</source>
        <translation>%1 Гц (%2 %)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>low-frequency drift</source>
        <translation>низкочастотный дрейф</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>high-frequency noise</source>
        <translation>высокочастотный шум</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>6.%1 IMO MSC.363(92) criterion: %2</source>
        <translation>6.%1 Критерий IMO MSC.363(92): %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Type test of an electronic inclinometer to IMO resolution MSC.363(92) by the methods of ISO/PAS 19697 (profile imo-msc363): the instrument&apos;s HRM sentence (IEC 61162-1) is compared at each report with the reference computed by the same definitions from the stand&apos;s encoder over the same window, lined up in time (the instrument&apos;s delay: %1 s).</source>
        <translation>Типовые испытания электронного инклинометра на соответствие резолюции ИМО MSC.363(92) по методам ISO/PAS 19697 (профиль imo-msc363): предложение HRM прибора (МЭК 61162-1) в каждом сообщении сравнивается с эталоном, вычисленным по тем же определениям из данных энкодера стенда на том же окне и совмещённым по времени (задержка прибора: %1 с).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The profile&apos;s parameters (heel steps, roll periods and amplitudes, durations, windows, limits) were set by the laboratory from its copy of the standard and are stored with the session; RollBench&apos;s defaults are documented in docs/imo-profile.md.</source>
        <translation>Параметры профиля (ступени крена, периоды и амплитуды качки, длительности, окна, пределы) заданы лабораторией по её экземпляру стандарта и хранятся вместе с сеансом; значения RollBench по умолчанию описаны в docs/imo-profile.md.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Profile parameters</source>
        <translation>Параметры профиля</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>heel angle</source>
        <translation>угол крена</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll period</source>
        <translation>период качки</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll amplitude to port</source>
        <translation>амплитуда качки на левый борт</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll amplitude to starboard</source>
        <translation>амплитуда качки на правый борт</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MSC.363(92), annex, section 3 (definitions): the actual heel angle is the momentary angle of roll referenced to a levelled ship; read at the static heel steps after settling. The heel under roll is the paper&apos;s dynamic error below.</source>
        <translation>MSC.363(92), приложение, раздел 3 (определения): фактический угол крена — мгновенный угол крена относительно выровненного судна; считывается на статических ступенях крена после установления. Крен при качке — динамическая погрешность по методу статьи ниже.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>MSC.363(92), annex, section 3 (definitions): the roll period is the time between two successive maximum values of heel angle on the same side of the ship; read during the regular and the irregular roll.</source>
        <translation>MSC.363(92), приложение, раздел 3 (определения): период качки — время между двумя последовательными максимумами угла крена на один и тот же борт; считывается при регулярной и нерегулярной качке.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>MSC.363(92), annex, section 3 (definitions): the roll amplitude is the maximum value of heel angle to port or starboard side; read during the regular and the irregular roll.</source>
        <translation>MSC.363(92), приложение, раздел 3 (определения): амплитуда качки — максимальное значение угла крена на левый или правый борт; считывается при регулярной и нерегулярной качке.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Limit (MSC.363(92), minimum accuracy; tested by ISO/PAS 19697): 5 % of reading or 1 deg, whichever is greater, at each reading.</source>
        <translation>Предел (MSC.363(92), минимальная точность; проверка по ISO/PAS 19697): 5 % показания или 1°, что больше, для каждого показания.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Limit (MSC.363(92), minimum accuracy; tested by ISO/PAS 19697): 5 % of reading or 1 s, whichever is greater, at each reading.</source>
        <translation>Предел (MSC.363(92), минимальная точность; проверка по ISO/PAS 19697): 5 % показания или 1 с, что больше, для каждого показания.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Expanded uncertainty U (GUM, k = 2) of each error: the stand&apos;s calibration, the encoder&apos;s and the sentence&apos;s resolution.</source>
        <translation>Расширенная неопределённость U (GUM, k = 2) каждой погрешности: калибровка стенда, разрешение энкодера и предложения.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Expanded uncertainty U (GUM, k = 2) of each error: the timing of the two reference maxima from the encoder&apos;s resolution at the peak&apos;s curvature, and the sentence&apos;s resolution.</source>
        <translation>Расширенная неопределённость U (GUM, k = 2) каждой погрешности: момент двух эталонных максимумов по разрешению энкодера при кривизне пика и разрешение предложения.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Readings (reports not used: the reference is not fixed within %1 s, by the hysteresis or the smoothing, the window precedes the run, or the roll is under %2 deg)</source>
        <translation>Показания (не использованы сообщения, где эталон не определён в пределах %1 с из-за гистерезиса или сглаживания, окно начинается до прогона или качка меньше %2°)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Largest error</source>
        <translation>Наибольшая погрешность</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS error</source>
        <translation>СКЗ погрешности</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reading nearest its limit</source>
        <translation>Показание, ближайшее к пределу</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>reading %1, error %2, limit %3, U %4</source>
        <translation>показание %1, погрешность %2, предел %3, U %4</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Decision (every reading)</source>
        <translation>Решение (по каждому показанию)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dynamic error sigma of the heel (paper&apos;s method, irregular roll)</source>
        <translation>Динамическая погрешность σ крена (метод статьи, нерегулярная качка)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 deg, U = %2 deg (k from the budget, 95 %)</source>
        <translation>%1°, U = %2° (k по бюджету, 95 %)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not analysed</source>
        <translation>не анализировалось</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The IMO MSC.363(92) criteria could not be evaluated: %1</source>
        <translation>Критерии IMO MSC.363(92) не удалось оценить: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Decision rule (ILAC-G8:09/2019, %1): a reading passes when |error| + U &lt;= limit and fails when |error| - U &gt; limit; the criterion passes when every reading passes and fails when one fails.</source>
        <translation>Правило принятия решения (ILAC-G8:09/2019, %1): отсчёт годен, если |погрешность| + U &lt;= предела, и не годен, если |погрешность| − U &gt; предела; критерий выполнен, если годны все отсчёты, и не выполнен, если не годен хотя бы один.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>guarded acceptance, guard band w = U</source>
        <translation>защищённая приёмка с защитной полосой w = U</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>simple acceptance, w = 0</source>
        <translation>простая приёмка, w = 0</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Decision rule (ISO/IEC 17025:2017 7.8.6; ILAC-G8:09/2019, %1): each reading of each criterion of the profile (sections 6.1-6.4) conforms when |error| + U does not exceed its limit and does not conform when |error| - U exceeds it, U being the reading&apos;s expanded uncertainty (JCGM 100:2008, k = 2); otherwise no statement is possible for it. The item conforms when every reading of every criterion conforms, does not conform when one does not, and otherwise no statement of conformity is possible. Where a tolerance T of the dynamic error sigma is specified, sigma + U must not exceed T as well.</source>
        <translation>Правило принятия решения (ISO/IEC 17025:2017 7.8.6; ILAC-G8:09/2019, %1): каждый отсчёт каждого критерия профиля (разделы 6.1–6.4) соответствует, если |погрешность| + U не превышает его предела, и не соответствует, если его превышает |погрешность| − U, где U — расширенная неопределённость отсчёта (JCGM 100:2008, k = 2); иначе заключение по нему невозможно. Объект соответствует, если соответствуют все отсчёты всех критериев, не соответствует, если не соответствует хотя бы один, иначе заключение о соответствии невозможно. Если установлен допуск T динамической погрешности sigma, sigma + U также не должна превышать T.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>CONFORMS to %1: every reading of the four criteria conforms.</source>
        <translation>СООТВЕТСТВУЕТ %1: все отсчёты четырёх критериев соответствуют.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>DOES NOT CONFORM to %1: %2 (a reading&apos;s error exceeds its limit by more than U).</source>
        <translation>НЕ СООТВЕТСТВУЕТ %1: %2 (погрешность отсчёта превышает его предел более чем на U).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>NO STATEMENT OF CONFORMITY to %1: %2 (a reading lies within U of its limit).</source>
        <translation>ЗАКЛЮЧЕНИЕ О СООТВЕТСТВИИ %1 НЕВОЗМОЖНО: %2 (отсчёт лежит в пределах U от своего предела).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> s</source>
        <translation> с</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>8.1 Opinions and interpretations</source>
        <translation>8.1 Мнения и интерпретации</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OPINION AND INTERPRETATION (ISO/IEC 17025:2017 7.8.7), not a result of the measurement: the error the item would show in service, predicted from this test, and how far the stand&apos;s result carries to the field.</source>
        <translation>МНЕНИЕ И ИНТЕРПРЕТАЦИЯ (ISO/IEC 17025:2017 7.8.7), не результат измерения: погрешность, которую объект покажет в эксплуатации, предсказанная по этому испытанию, и насколько результат стенда переносится на натурные условия.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Basis: the frequency response H(f) and the noise of the item estimated from the dynamic run %1 (the equalised multisine), applied to the roll the stand reproduced from a field record in run %2 (the field replay), which was also measured.</source>
        <translation>Основание: частотная характеристика H(f) и шум объекта, оценённые по динамическому прогону %1 (выровненный полигармонический сигнал), применённые к качке, которую стенд воспроизвёл по натурной записи в прогоне %2 (воспроизведение натурной записи), также измеренном.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Predicted dynamic error σ in service</source>
        <translation>Предсказанная динамическая погрешность σ в эксплуатации</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, U = %2 (k = %3)</source>
        <translation>%1, U = %2 (k = %3)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Of it: from the motion, from the noise</source>
        <translation>В том числе: от движения, от шума</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The roll it is predicted for</source>
        <translation>Качка, для которой дан прогноз</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS %1, peak period %2 s</source>
        <translation>СКЗ %1, период максимума %2 с</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Share of that roll&apos;s variance outside the band the stand run covered (not in the prediction)</source>
        <translation>Доля дисперсии этой качки вне полосы, охваченной прогоном стенда (не входит в прогноз)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Measured σ, equalised multisine</source>
        <translation>Измеренная σ, выровненный полигармонический сигнал</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Measured σ, field replay</source>
        <translation>Измеренная σ, воспроизведение натурной записи</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, U = %2</source>
        <translation>%1, U = %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>E_n = |a − b| / √(U_a² + U_b²)</source>
        <translation>E_n = |a − b| / √(U_a² + U_b²)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>multisine–replay %1, prediction–replay %2, prediction–multisine %3</source>
        <translation>полигармонический–воспроизведение %1, прогноз–воспроизведение %2, прогноз–полигармонический %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Method: σ_pred² = ∫ |H(f) − 1|² S_roll(f) df + ∫ G_noise(f) df over the covered band (Bendat &amp; Piersol, Random Data, 4th ed., 2010); U from the random error of H, the noise estimate and the sampling of the roll spectrum (JCGM 100:2008). E_n ≤ 1 means the two agree within their uncertainties. The prediction assumes the item linear and mounted as on the stand; a different lever arm on the ship changes it (docs/method.md).</source>
        <translation>Метод: σ_pred² = ∫ |H(f) − 1|² S_roll(f) df + ∫ G_noise(f) df по охваченной полосе (Bendat &amp; Piersol, Random Data, 4-е изд., 2010); U — от случайной погрешности H, оценки шума и выборочности спектра качки (JCGM 100:2008). E_n ≤ 1 означает согласие двух значений в пределах их неопределённостей. Прогноз предполагает объект линейным и установленным так же, как на стенде; другое плечо установки на судне меняет его (docs/method.md).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Lever arm (the item&apos;s height above the roll axis)</source>
        <translation>Плечо (высота объекта над осью качки)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>on the stand %1, on the ship %2</source>
        <translation>на стенде %1, на судне %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 m</source>
        <translation>%1 м</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not given</source>
        <translation>не задано</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Basis: the frequency response H(f) and the noise of the item estimated from the dynamic run %1, applied to the operating condition below.</source>
        <translation>Основа: частотная характеристика H(f) и шум объекта, оценённые по динамическому прогону %1 и применённые к условиям эксплуатации ниже.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Operating condition</source>
        <translation>Условия эксплуатации</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Measured σ on the stand</source>
        <translation>Измеренная σ на стенде</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ of the sea trial (as entered)</source>
        <translation>σ морского испытания (как введено)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, U not given (0 in E_n)</source>
        <translation>%1, U не задана (0 в E_n)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stand–prediction %1, prediction–sea trial %2, stand–sea trial %3</source>
        <translation>стенд–прогноз %1, прогноз–морское испытание %2, стенд–морское испытание %3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>H moved from the stand&apos;s lever arm to the ship&apos;s before the prediction.</source>
        <translation>Перед прогнозом H пересчитана с плеча на стенде на плечо на судне.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>H not moved between lever arms (both are needed): the prediction assumes the item mounted on the ship as on the stand.</source>
        <translation>H не пересчитана между плечами (нужны оба): прогноз предполагает установку объекта на судне так же, как на стенде.</translation>
    </message>
    <message>
        <location line="-66"/>
        <source>pass</source>
        <translation>соответствует</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>fail</source>
        <translation>не соответствует</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no statement</source>
        <translation>без заключения</translation>
    </message>
</context>
<context>
    <name>rb::session::Integrity</name>
    <message>
        <location filename="../../core/session/integrity.cpp" line="+23"/>
        <source>the header&apos;s page size %1 is invalid</source>
        <translation>недопустимый размер страницы в заголовке: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>truncated or extended: %1 bytes is not a whole number of %2-byte pages</source>
        <translation>файл усечён или дополнен: %1 байт — не целое число страниц по %2 байт</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>truncated: the header says %1 pages (%2 bytes), the file has %3 bytes</source>
        <translation>файл усечён: по заголовку %1 страниц (%2 байт), в файле %3 байт</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>chunk %1 (stream %2, seq %3)</source>
        <translation>блок %1 (поток %2, номер %3)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>sequence jumps from %1 to %2: chunks are missing</source>
        <translation>нумерация переходит с %1 на %2: блоки отсутствуют</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>analysis %1</source>
        <translation>анализ %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the stored result does not match its SHA-256</source>
        <translation>сохранённый результат не совпадает со своим SHA-256</translation>
    </message>
    <message>
        <location line="-26"/>
        <source>audit entry %1</source>
        <translation>запись журнала аудита %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the samples, runs, analyses or metadata differ from those recorded when the session was closed (%1 chunks then, %2 now)</source>
        <translation>отсчёты, прогоны, анализы или метаданные отличаются от зафиксированных при закрытии сеанса (тогда %1 блоков, сейчас %2)</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>closed, but no session.close entry</source>
        <translation>сеанс закрыт, но записи session.close нет</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>%1: recording in progress: nothing committed yet</source>
        <translation>%1: идёт запись: ещё ничего не зафиксировано</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>has a write-ahead log: the file was not closed; its last commits are read from the log</source>
        <translation>есть журнал упреждающей записи: файл не был закрыт; последние фиксации читаются из журнала</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>whole-file CRC-32 is %1 but the seal says %2: the file was changed or damaged after it was closed</source>
        <translation>CRC-32 всего файла равна %1, а в печати указано %2: файл изменён или повреждён после закрытия</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>unreadable</source>
        <translation>не читается</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>recording in progress: this is a snapshot of what the writer has committed so far</source>
        <translation>идёт запись: это снимок того, что записывающий процесс успел зафиксировать</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>a review is in progress: the session is open for append</source>
        <translation>идёт просмотр: сеанс открыт для дополнения</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>recording was interrupted (kill, crash or power loss): runs left running read as interrupted</source>
        <translation>запись была прервана (принудительное завершение, сбой или отключение питания): незавершённые прогоны считаются прерванными</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>a review was interrupted before it was closed</source>
        <translation>проверка была прервана до закрытия</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>unknown state &apos;%1&apos;</source>
        <translation>неизвестное состояние «%1»</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>closed, but its whole-file seal is missing</source>
        <translation>сеанс закрыт, но печать всего файла отсутствует</translation>
    </message>
</context>
<context>
    <name>rb::session::LiveLock</name>
    <message>
        <location filename="../../core/session/live_lock.cpp" line="+41"/>
        <source>%1: recording in progress (a writer holds the session open); re-analyse it after the recording has closed</source>
        <translation>%1: идёт запись (сеанс удерживается записывающим процессом); повторный анализ возможен только после окончания записи</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: recording in progress (a writer holds the session open); issue a protocol of it after the recording has closed</source>
        <translation>%1: идёт запись (сеанс удерживается записывающим процессом); протокол можно выпустить только после окончания записи</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: recording in progress (a writer holds the session open); change it after the recording has closed</source>
        <translation>%1: идёт запись (сеанс удерживается записывающим процессом); изменить его можно только после окончания записи</translation>
    </message>
</context>
<context>
    <name>rb::ui::AllanPlot</name>
    <message>
        <location filename="../../ui/plots/allan_plot.cpp" line="+28"/>
        <source>τ, s</source>
        <translation>τ, с</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Allan deviation σ(τ), °</source>
        <translation>Отклонение Аллана σ(τ), °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ(τ), 68 % interval</source>
        <translation>σ(τ), интервал 68 %</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>white angle noise (slope −½)</source>
        <translation>белый шум угла (наклон −½)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>bias instability (slope 0)</source>
        <translation>нестабильность смещения (наклон 0)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>random walk (slope +½)</source>
        <translation>случайное блуждание (наклон +½)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>fitted model</source>
        <translation>подобранная модель</translation>
    </message>
    <message>
        <location line="+92"/>
        <source>−½: N = %1 °·s^½</source>
        <translation>−½: N = %1 °·с^½</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>0: B = %1 ° at τ = %2 s</source>
        <translation>0: B = %1 ° при τ = %2 с</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>+½: K = %1 °/s^½</source>
        <translation>+½: K = %1 °/с^½</translation>
    </message>
</context>
<context>
    <name>rb::ui::ArchivePanel</name>
    <message>
        <location filename="../../ui/browser/archive_panel.cpp" line="+25"/>
        <source>serial</source>
        <translation>зав. №</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>model</source>
        <translation>модель</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>since YYYY-MM-DD</source>
        <translation>с ГГГГ-ММ-ДД</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>any verdict</source>
        <translation>любое заключение</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>pass</source>
        <translation>соответствует</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>fail</source>
        <translation>не соответствует</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>no verdict</source>
        <translation>без заключения</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Refresh</source>
        <translation>О&amp;бновить</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Trend of the model</source>
        <translation>&amp;Тренд по модели</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Connection…</source>
        <translation>Подключение…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Push queued now</source>
        <translation>Отправить очередь сейчас</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Trend of %1</source>
        <translation>Тренд: %1</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Trend</source>
        <translation>Тренд</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Type the model whose trend to show.</source>
        <translation>Введите модель, тренд которой нужно показать.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Queue: empty</source>
        <translation>Очередь: пусто</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Queue: %1 waiting</source>
        <translation>Очередь: ожидают отправки: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pushes wait here while the archive is unreachable</source>
        <translation>Здесь ждут отправки, пока архив недоступен</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+25"/>
        <source>Archive connection</source>
        <translation>Подключение к архиву</translation>
    </message>
    <message>
        <location line="-20"/>
        <source>Push each finished test automatically</source>
        <translation>Отправлять каждое завершённое испытание автоматически</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No password here: libpq reads it from ~/.pgpass, PGPASSFILE or a service file.</source>
        <translation>Пароль здесь не вводится: libpq берёт его из ~/.pgpass, PGPASSFILE или файла служб.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Server (libpq URL)</source>
        <translation>Сервер (URL libpq)</translation>
    </message>
</context>
<context>
    <name>rb::ui::ArchiveSource</name>
    <message>
        <location filename="../../ui/browser/archive_source.cpp" line="+29"/>
        <location line="+28"/>
        <source>Archive</source>
        <translation>Архив</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Archive trend</source>
        <translation>Тренд по архиву</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Archive queue</source>
        <translation>Очередь архива</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>no archive connection is set (Archive settings)</source>
        <translation>подключение к архиву не задано (настройки архива)</translation>
    </message>
</context>
<context>
    <name>rb::ui::ArchiveTableModel</name>
    <message>
        <location filename="../../ui/browser/archive_table_model.cpp" line="+42"/>
        <source>%1, content %2</source>
        <translation>%1, содержимое %2</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Id</source>
        <translation>№</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Device</source>
        <translation>Устройство</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Serial</source>
        <translation>Зав. №</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Archived test</source>
        <translation>Дата испытания</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>σ, °</source>
        <translation>σ, °</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>U, °</source>
        <translation>U, °</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Verdict</source>
        <translation>Заключение</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stand</source>
        <translation>Стенд</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>QA</source>
        <translation>ОТК</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Marks</source>
        <translation>Отметки</translation>
    </message>
</context>
<context>
    <name>rb::ui::ArchiveTrendChart</name>
    <message>
        <location filename="../../ui/browser/archive_trend_chart.cpp" line="+39"/>
        <source>Model %1: σ and U of every archived test</source>
        <translation>Модель %1: σ и U всех испытаний в архиве</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>σ, °</source>
        <translation>σ, °</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>U, °</source>
        <translation>U, °</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>outside the limits</source>
        <translation>за контрольными границами</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>mean σ of accepted</source>
        <translation>среднее σ принятых</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>control limits (mean ± 3 sd)</source>
        <translation>контрольные границы (среднее ± 3 СКО)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>test date (UTC)</source>
        <translation>дата испытания (UTC)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>°</source>
        <translation>°</translation>
    </message>
</context>
<context>
    <name>rb::ui::ConditionsPage</name>
    <message>
        <location filename="../../ui/wizard/conditions_page.cpp" line="+23"/>
        <source>Operating conditions</source>
        <translation>Условия эксплуатации</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The ship roll the stand is to reproduce: load a field record, measure it now with the connected sensor, or model it from a sea state and the ship.</source>
        <translation>Качка судна, которую воспроизводит стенд: загрузите натурную запись, измерьте её сейчас подключённым датчиком или рассчитайте по модели волнения и судна.</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+3"/>
        <source>frequency, Hz</source>
        <translation>частота, Гц</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>amplitude, °</source>
        <translation>амплитуда, °</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>PSD, °²/Hz</source>
        <translation>СПМ, °²/Гц</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Source</source>
        <translation>Источник</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Field record (CSV)</source>
        <translation>&amp;Натурная запись (CSV)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Measure now with the sensor</source>
        <translation>&amp;Измерить сейчас датчиком</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sea &amp;model</source>
        <translation>&amp;Модель волнения</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Browse…</source>
        <translation>Обзор…</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+125"/>
        <source>Field record</source>
        <translation>Натурная запись</translation>
    </message>
    <message>
        <location line="-124"/>
        <source>Records (*.csv *.txt);;All files (*)</source>
        <translation>Записи (*.csv *.txt);;Все файлы (*)</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+23"/>
        <location line="+2"/>
        <source> s</source>
        <translation> с</translation>
    </message>
    <message>
        <location line="-24"/>
        <source>File</source>
        <translation>Файл</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Angle column</source>
        <translation>Столбец угла</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Measure for</source>
        <translation>Измерять</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Compute spectrum</source>
        <translation>&amp;Рассчитать спектр</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>JONSWAP</source>
        <translation>JONSWAP</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pierson–Moskowitz (ITTC)</source>
        <translation>Пирсон–Московиц (МКОБ)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> m</source>
        <translation> м</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Sea spectrum</source>
        <translation>Спектр волнения</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Hs</source>
        <translation>Hs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tp</source>
        <translation>Tp</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>γ</source>
        <translation>γ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll period</source>
        <translation>Период качки</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll damping ζ</source>
        <translation>Демпфирование качки ζ</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Compute the spectrum of the operating conditions first.</source>
        <translation>Сначала рассчитайте спектр условий эксплуатации.</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>The field record %1 holds %2 samples; its spectrum needs at least %3.</source>
        <translation>Натурная запись %1 содержит %2 отсчётов; для расчёта спектра нужно не меньше %3.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The field record %1 cannot be analysed: %2</source>
        <translation>Натурную запись %1 нельзя проанализировать: %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Choose the field record file.</source>
        <translation>Выберите файл натурной записи.</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Sea model</source>
        <translation>Модель волнения</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1, Hs %2 m, Tp %3 s; roll period %4 s, damping %5</source>
        <translation>%1, Hs %2 м, Tp %3 с; период качки %4 с, демпфирование %5</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/conditions_page_show.cpp" line="+16"/>
        <source>amplitude</source>
        <translation>амплитуда</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>PSD</source>
        <translation>СПМ</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 — significant amplitude 2√m0 = %2°, σ = %3°, peak period %4 s, mean period %5 s, 95 % of the variance in %6–%7 Hz</source>
        <translation>%1 — значительная амплитуда 2√m0 = %2°, σ = %3°, период пика %4 с, средний период %5 с, 95 % дисперсии в полосе %6–%7 Гц</translation>
    </message>
    <message>
        <location line="+14"/>
        <location line="+21"/>
        <source>Measure now</source>
        <translation>Измерить сейчас</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>measured now with %1</source>
        <translation>измерено сейчас: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>measured now</source>
        <translation>измерено сейчас</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The sensor link was lost: %1</source>
        <translation>Связь с датчиком потеряна: %1</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/conditions_page_lever.cpp" line="+20"/>
        <source>not given</source>
        <translation>не задано</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Lever arm: the sensor&apos;s height above the roll axis</source>
        <translation>Плечо: высота датчика над осью качки</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>on the stand, m</source>
        <translation>на стенде, м</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>on the ship, m</source>
        <translation>на судне, м</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>(both given: the prediction moves H from the one to the other)</source>
        <translation>(если заданы оба, прогноз пересчитывает H с одного на другое)</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>The lever arm %1 (%2) is not a height in m within ±%3 m.</source>
        <translation>Плечо %1 (%2) не является высотой в м в пределах ±%3 м.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>on the stand</source>
        <translation>на стенде</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>on the ship</source>
        <translation>на судне</translation>
    </message>
</context>
<context>
    <name>rb::ui::ConnectionCheck</name>
    <message>
        <location filename="../../ui/wizard/connection_check.cpp" line="+26"/>
        <source>Stand: %1 %2, serial %3</source>
        <translation>Стенд: %1 %2, зав. № %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stand: %1</source>
        <translation>Стенд: %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stand limits: ±%1°, %2°/s, %3°/s²</source>
        <translation>Пределы стенда: ±%1°, %2°/с, %3°/с²</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Sensor: %1</source>
        <translation>Датчик: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Sensor: %1, roll %2°</source>
        <translation>Датчик: %1, крен %2°</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Stand: no answer</source>
        <translation>Стенд: нет ответа</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor: opened, but no samples arrived</source>
        <translation>Датчик: открыт, но отсчёты не поступают</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor: no answer</source>
        <translation>Датчик: нет ответа</translation>
    </message>
</context>
<context>
    <name>rb::ui::DeviceSettingsDialog</name>
    <message>
        <location filename="../../ui/main/device_settings_dialog.cpp" line="+26"/>
        <source>Device settings</source>
        <translation>Настройки устройств</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stand (serial)</source>
        <translation>Стенд (последовательный порт)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stand (simulated)</source>
        <translation>Стенд (симулятор)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor (serial)</source>
        <translation>Датчик (последовательный порт)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sensor (simulated)</source>
        <translation>Датчик (симулятор)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Test connection</source>
        <translation>&amp;Проверить связь</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Nothing was saved. %1 (tab &quot;%2&quot;)</source>
        <translation>Ничего не сохранено. %1 (вкладка «%2»)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Connecting…</source>
        <translation>Подключение…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Connected.</source>
        <translation>Подключено.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Not connected.</source>
        <translation>Не подключено.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Not connected: %1</source>
        <translation>Не подключено: %1</translation>
    </message>
</context>
<context>
    <name>rb::ui::ImoProfilePage</name>
    <message>
        <location filename="../../ui/wizard/imo_profile_page.cpp" line="+56"/>
        <location line="+244"/>
        <source>IMO MSC.363(92) profile</source>
        <translation>Профиль IMO MSC.363(92)</translation>
    </message>
    <message>
        <location line="-242"/>
        <source>The type test of an electronic inclinometer (imo-msc363): static heel, regular roll and irregular roll, the instrument&apos;s HRM readings against the stand. The defaults are RollBench&apos;s; set them from the laboratory&apos;s copy of the standard.</source>
        <translation>Типовое испытание электронного креномера (imo-msc363): статический крен, регулярная и нерегулярная качка, показания HRM прибора против стенда. Значения по умолчанию — RollBench; установите их по экземпляру стандарта лаборатории.</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Static heel</source>
        <translation>Статический крен</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Heel angles in degrees, e.g. 5, 10, -5, -10, 0</source>
        <translation>Углы крена в градусах, например 5, 10, -5, -10, 0</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+18"/>
        <location line="+11"/>
        <location line="+16"/>
        <source> s</source>
        <translation> с</translation>
    </message>
    <message>
        <location line="-44"/>
        <source>Heel steps, °</source>
        <translation>Ступени крена, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Transition</source>
        <translation>Переход</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Settling</source>
        <translation>Успокоение</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reading hold</source>
        <translation>Выдержка для отсчёта</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Regular roll</source>
        <translation>Регулярная качка</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Roll periods in seconds, e.g. 4, 8, 12</source>
        <translation>Периоды качки в секундах, например 4, 8, 12</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll amplitudes in degrees, e.g. 2, 5, 10, 15</source>
        <translation>Амплитуды качки в градусах, например 2, 5, 10, 15</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Roll periods, s</source>
        <translation>Периоды качки, с</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll amplitudes, °</source>
        <translation>Амплитуды качки, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Steady cycles</source>
        <translation>Установившихся циклов</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rest between runs</source>
        <translation>Покой между прогонами</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Irregular roll</source>
        <translation>Нерегулярная качка</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The operating conditions&apos; spectrum scaled to this RMS roll; 0 keeps its level</source>
        <translation>Спектр условий эксплуатации, масштабированный к этому СКЗ качки; 0 — сохранить его уровень</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Duration</source>
        <translation>Длительность</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS roll</source>
        <translation>СКЗ качки</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Limits and decision</source>
        <translation>Пределы и решение</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>guarded acceptance (ILAC-G8)</source>
        <translation>защищённая приёмка (ILAC-G8)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>simple acceptance</source>
        <translation>простая приёмка</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Angle limit: % of reading, at least</source>
        <translation>Предел для углов: % от показания, не менее</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time limit: % of reading, at least</source>
        <translation>Предел для времени: % от показания, не менее</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Decision rule</source>
        <translation>Правило принятия решения</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Stand time: static heel %1 s, regular roll %2 s, irregular roll %3 s; %4 min in all (about %5 min at %6×).</source>
        <translation>Время стенда: статический крен %1 с, регулярная качка %2 с, нерегулярная качка %3 с; всего %4 мин (около %5 мин при %6×).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Not a profile yet: %1</source>
        <translation>Профиль ещё не задан: %1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Heel steps</source>
        <translation>Ступени крена</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll periods</source>
        <translation>Периоды качки</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll amplitudes</source>
        <translation>Амплитуды качки</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: &quot;%2&quot; is not a list of numbers (e.g. 5, 10, -5).</source>
        <translation>%1: «%2» — не список чисел (например 5, 10, -5).</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>The profile&apos;s parameters: %1</source>
        <translation>Параметры профиля: %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The irregular roll needs the operating conditions&apos; spectrum.</source>
        <translation>Для нерегулярной качки нужен спектр условий эксплуатации.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Building the profile&apos;s stand programs…</source>
        <translation>Построение программ стенда для профиля…</translation>
    </message>
</context>
<context>
    <name>rb::ui::LabSettingsDialog</name>
    <message>
        <location filename="../../ui/main/lab_settings_dialog.cpp" line="+17"/>
        <source>Lab settings</source>
        <translation>Настройки лаборатории</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>One person per line</source>
        <translation>По одному человеку в строке</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>empty: a self-signed test certificate</source>
        <translation>пусто: самоподписанный тестовый сертификат</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Browse…</source>
        <translation>Обзор…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Signing certificate</source>
        <translation>Сертификат для подписи</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PKCS#12 (*.p12 *.pfx)</source>
        <translation>PKCS#12 (*.p12 *.pfx)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Lab name *</source>
        <translation>Название лаборатории *</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Address *</source>
        <translation>Адрес *</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Authorising persons</source>
        <translation>Лица, утверждающие протокол</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Certificate</source>
        <translation>Сертификат</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session folder *</source>
        <translation>Папка сеансов *</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Lab name</source>
        <translation>Название лаборатории</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Address</source>
        <translation>Адрес</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session folder</source>
        <translation>Папка сеансов</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Please fill in the required fields: %1.</source>
        <translation>Заполните обязательные поля: %1.</translation>
    </message>
</context>
<context>
    <name>rb::ui::LinearityChart</name>
    <message>
        <location filename="../../ui/plots/linearity_chart.cpp" line="+35"/>
        <source>Gain K against period</source>
        <translation>Коэффициент передачи K в зависимости от периода</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>fail</source>
        <translation>не соответствует</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>±%1°</source>
        <translation>±%1°</translation>
    </message>
    <message>
        <location line="-44"/>
        <source>period T, s</source>
        <translation>период T, с</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>gain K</source>
        <translation>коэффициент K</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>1 − tolerance</source>
        <translation>1 − допуск</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1 + tolerance</source>
        <translation>1 + допуск</translation>
    </message>
</context>
<context>
    <name>rb::ui::LinearityPage</name>
    <message>
        <location filename="../../ui/wizard/linearity_page.cpp" line="+31"/>
        <location filename="../../ui/wizard/linearity_page_run.cpp" line="+58"/>
        <location line="+60"/>
        <source>Linearity</source>
        <translation>Линейность</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stage 1: harmonic motion over a grid of periods and amplitudes. The gain K = |Y|/|X| of each point from a least-squares sine fit; the channel is linear when every |K − 1| is within the tolerance.</source>
        <translation>Этап 1: гармоническое движение на сетке периодов и амплитуд. Коэффициент передачи K = |Y|/|X| в каждой точке — по МНК-аппроксимации синусоидой; канал линеен, если каждое |K − 1| не превышает допуска.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Grid</source>
        <translation>Сетка</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Skip stage 1 (stated as a deviation in the protocol)</source>
        <translation>Пропустить этап 1 (указывается в протоколе как отступление)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Run linearity</source>
        <translation>&amp;Выполнить проверку линейности</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Stop</source>
        <translation>&amp;Стоп</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the linearity grid was stopped by the operator</source>
        <translation>проверка линейности остановлена оператором</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Periods, s</source>
        <translation>Периоды, с</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Amplitudes, °</source>
        <translation>Амплитуды, °</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cycles per point</source>
        <translation>Циклов в точке</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tolerance on |K − 1|</source>
        <translation>Допуск на |K − 1|</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>time, s</source>
        <translation>время, с</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>angle, °</source>
        <translation>угол, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stand x</source>
        <translation>стенд x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sensor y</source>
        <translation>датчик y</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Run the linearity grid, or skip stage 1.</source>
        <translation>Выполните проверку линейности или пропустите этап 1.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Periods and amplitudes must be lists of positive numbers, e.g. 3, 5, 7, 10.</source>
        <translation>Периоды и амплитуды должны быть списками положительных чисел, например 3, 5, 7, 10.</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>The grid point T = %1 s, A = ±%2° lies outside the stand&apos;s frequency band %3–%4 Hz. Nothing was run.</source>
        <translation>Точка сетки T = %1 с, A = ±%2° лежит вне частотного диапазона стенда %3–%4 Гц. Ничего не выполнялось.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The grid point T = %1 s, A = ±%2° needs ±%3° of angle; the stand allows ±%4°. Nothing was run.</source>
        <translation>Точке сетки T = %1 с, A = ±%2° нужен угол ±%3°; стенд допускает ±%4°. Ничего не выполнялось.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The grid point T = %1 s, A = ±%2° needs %3°/s of rate; the stand allows %4°/s. Nothing was run.</source>
        <translation>Точке сетки T = %1 с, A = ±%2° нужна скорость %3°/с; стенд допускает %4°/с. Ничего не выполнялось.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The grid point T = %1 s, A = ±%2° needs %3°/s² of acceleration; the stand allows %4°/s². Nothing was run.</source>
        <translation>Точке сетки T = %1 с, A = ±%2° нужно ускорение %3°/с²; стенд допускает %4°/с². Ничего не выполнялось.</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Point %1 of %2; about %3:%4 left</source>
        <translation>Точка %1 из %2; осталось около %3:%4</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/linearity_page_run.cpp" line="-70"/>
        <location line="+4"/>
        <source>linearity T = %1 s, A = %2°</source>
        <translation>линейность T = %1 с, A = %2°</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Running %1…</source>
        <translation>Выполняется %1…</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>Linearity fit</source>
        <translation>Аппроксимация линейности</translation>
    </message>
    <message>
        <location line="-22"/>
        <source>The run at T = %1 s, A = %2° did not complete: %3</source>
        <translation>Прогон при T = %1 с, A = %2° не завершён: %3</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>The linearity run cannot start: %1.</source>
        <translation>Проверку линейности нельзя запустить: %1.</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>The linearity grid was stopped.</source>
        <translation>Проверка линейности на сетке остановлена.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>stage 1 of the test</source>
        <translation>этап 1 испытания</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>K = %1 ± %2 over %3 points: linear within the tolerance</source>
        <translation>K = %1 ± %2 по %3 точкам: линеен в пределах допуска</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>K = %1 ± %2 over %3 points: NOT linear within the tolerance</source>
        <translation>K = %1 ± %2 по %3 точкам: НЕ линеен в пределах допуска</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>T = %1 s</source>
        <translation>T = %1 с</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>K at ±%1°</source>
        <translation>K при ±%1°</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>phase %1°, residual %2°, THD %3 %</source>
        <translation>фаза %1°, остаток %2°, КНИ %3 %</translation>
    </message>
</context>
<context>
    <name>rb::ui::MainWindow</name>
    <message>
        <location filename="../../ui/main/main_window.cpp" line="+43"/>
        <source>RollBench — dynamic error of navigation sensors</source>
        <translation>RollBench — динамическая погрешность навигационных датчиков</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Verification</source>
        <translation>Проверка</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>RollBench %1 (git %2)</source>
        <translation>RollBench %1 (git %2)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&lt;h2&gt;RollBench&lt;/h2&gt;&lt;p&gt;Tests the dynamic error of inclinometers, gyro verticals and other navigation sensors under ship roll reproduced on a motion stand (Gryazin &amp;amp; Belova, 2023).&lt;/p&gt;</source>
        <translation>&lt;h2&gt;RollBench&lt;/h2&gt;&lt;p&gt;Испытание динамической погрешности инклинометров, гировертикалей и других навигационных датчиков при качке судна, воспроизводимой на стенде (Грязин и Белова, 2023).&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+7"/>
        <location filename="../../ui/main/main_window_menus.cpp" line="+26"/>
        <source>&amp;New test…</source>
        <translation>&amp;Новое испытание…</translation>
    </message>
    <message>
        <location line="+2"/>
        <location filename="../../ui/main/main_window_menus.cpp" line="+2"/>
        <source>&amp;Open session…</source>
        <translation>&amp;Открыть сеанс…</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../../ui/main/main_window_menus.cpp" line="+4"/>
        <source>Session &amp;browser</source>
        <translation>&amp;Обозреватель сеансов</translation>
    </message>
    <message>
        <location line="+9"/>
        <location filename="../../ui/main/main_window_menus.cpp" line="-3"/>
        <source>&amp;Recent sessions</source>
        <translation>&amp;Недавние сеансы</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>A test is open; finish or cancel it before a new one.</source>
        <translation>Испытание уже открыто; завершите или отмените его, прежде чем начать новое.</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Open session</source>
        <translation>Открыть сеанс</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RollBench sessions (*.rbsession)</source>
        <translation>Сеансы RollBench (*.rbsession)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>RollBench — %1 (read-only)</source>
        <translation>RollBench — %1 (только чтение)</translation>
    </message>
    <message>
        <location filename="../../ui/main/main_window_menus.cpp" line="-5"/>
        <source>&amp;File</source>
        <translation>&amp;Файл</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&amp;Quit</source>
        <translation>В&amp;ыход</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Settings</source>
        <translation>&amp;Настройки</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Devices…</source>
        <translation>&amp;Устройства…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Lab…</source>
        <translation>&amp;Лаборатория…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lan&amp;guage</source>
        <translation>&amp;Язык</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Follow the system</source>
        <translation>Как в системе</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Help</source>
        <translation>&amp;Справка</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;About RollBench</source>
        <translation>&amp;О программе RollBench</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>About RollBench</source>
        <translation>О программе RollBench</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;p&gt;&lt;b&gt;RollBench %1&lt;/b&gt; (git %2)&lt;/p&gt;&lt;p&gt;Measures the dynamic error of navigation sensors under ship motion reproduced on a motion stand, by the method of D. G. Gryazin and O. O. Belova (2023).&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;RollBench %1&lt;/b&gt; (git %2)&lt;/p&gt;&lt;p&gt;Измеряет динамическую погрешность навигационных датчиков при движении судна, воспроизводимом на стенде, по методике Д. Г. Грязина и О. О. Беловой (2023).&lt;/p&gt;</translation>
    </message>
</context>
<context>
    <name>rb::ui::PlotTools</name>
    <message>
        <location filename="../../ui/plots/plot_tools.cpp" line="+100"/>
        <source>A: %1, %2</source>
        <translation>A: %1, %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>B: %1, %2</source>
        <translation>B: %1, %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Δx = %1, Δy = %2</source>
        <translation>Δx = %1, Δy = %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1/Δx = %1</source>
        <translation>1/Δx = %1</translation>
    </message>
    <message>
        <location line="+104"/>
        <source>Pan</source>
        <translation>Сдвиг</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag to pan, wheel to zoom</source>
        <translation>Перетаскивание сдвигает, колесо масштабирует</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zoom box</source>
        <translation>Рамка</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag a box to zoom into it</source>
        <translation>Обведите рамкой область для увеличения</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Fit</source>
        <translation>Всё</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show all the data</source>
        <translation>Показать все данные</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Markers</source>
        <translation>Маркеры</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Click to place markers A and B; shows Δx, Δy, 1/Δx</source>
        <translation>Щелчок ставит маркеры A и B; показываются Δx, Δy, 1/Δx</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Peaks</source>
        <translation>Пики</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Label the largest peaks in view</source>
        <translation>Подписать наибольшие видимые пики</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Image…</source>
        <translation>Рисунок…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export the plot as PNG, SVG or PDF</source>
        <translation>Экспорт графика в PNG, SVG или PDF</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>CSV…</source>
        <translation>CSV…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export the plotted data as CSV</source>
        <translation>Экспорт данных графика в CSV</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+5"/>
        <source>Export plotted data</source>
        <translation>Экспорт данных графика</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>CSV file (*.csv)</source>
        <translation>Файл CSV (*.csv)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The data could not be written to %1.</source>
        <translation>Не удалось записать данные в %1.</translation>
    </message>
</context>
<context>
    <name>rb::ui::PlotView</name>
    <message>
        <location filename="../../ui/plots/plot_view.cpp" line="+221"/>
        <source>Fit to data</source>
        <translation>Вписать данные</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Logarithmic y axis</source>
        <translation>Логарифмическая ось y</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Export as PNG, SVG or PDF…</source>
        <translation>Экспорт в PNG, SVG или PDF…</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+5"/>
        <source>Export plot</source>
        <translation>Экспорт графика</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>Изображение PNG (*.png);;Рисунок SVG (*.svg);;Документ PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The plot could not be written to %1.</source>
        <translation>Не удалось записать график в %1.</translation>
    </message>
</context>
<context>
    <name>rb::ui::ProgramPage</name>
    <message>
        <location filename="../../ui/wizard/program_page.cpp" line="+35"/>
        <location line="+182"/>
        <source>Stand program</source>
        <translation>Программа стенда</translation>
    </message>
    <message>
        <location line="-180"/>
        <source>A multisine whose spectrum matches the target in every band, on whole cycles, within the stand&apos;s limits. Edit the harmonics if needed; a trial run equalises the program to what the stand really does.</source>
        <translation>Полигармонический сигнал, спектр которого совпадает с целевым в каждой полосе, на целом числе периодов и в пределах возможностей стенда. При необходимости отредактируйте гармоники; пробный прогон выравнивает программу по фактическому движению стенда.</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+10"/>
        <source>frequency, Hz</source>
        <translation>частота, Гц</translation>
    </message>
    <message>
        <location line="-10"/>
        <source>amplitude, °</source>
        <translation>амплитуда, °</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>phase, rad</source>
        <translation>фаза, рад</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>time, s</source>
        <translation>время, с</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>angle, °</source>
        <translation>угол, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../../ui/wizard/program_page_view.cpp" line="+45"/>
        <source>program</source>
        <translation>программа</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PSD, °²/Hz</source>
        <translation>СПМ, °²/Гц</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Waveform</source>
        <translation>Форма сигнала</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Predicted vs target</source>
        <translation>Прогноз и цель</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Synthesis</source>
        <translation>Синтез</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>multisine</source>
        <translation>полигармоника</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>waveform (replay the field record)</source>
        <translation>форма сигнала (воспроизведение натурной записи)</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+2"/>
        <source> s</source>
        <translation> с</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>minimum crest factor</source>
        <translation>минимальный пик-фактор</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>random</source>
        <translation>случайные</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Synthesise</source>
        <translation>&amp;Синтезировать</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Trial run and equalise</source>
        <translation>&amp;Пробный прогон и выравнивание</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Sto&amp;p</source>
        <translation>Ст&amp;оп</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the trial run was stopped by the operator</source>
        <translation>пробный прогон остановлен оператором</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%p% — about %1:%2 left in this trial run</source>
        <translation>%p% — до конца пробного прогона около %1:%2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Program</source>
        <translation>Программа</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Harmonics</source>
        <translation>Гармоники</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Duration</source>
        <translation>Длительность</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ramps</source>
        <translation>Плавный пуск/останов</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Phases</source>
        <translation>Фазы</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seed</source>
        <translation>Начальное число</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Synthesise a program first.</source>
        <translation>Сначала синтезируйте программу.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The program exceeds the stand&apos;s limits; lower the amplitudes.</source>
        <translation>Программа выходит за пределы стенда; уменьшите амплитуды.</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/program_page_trial.cpp" line="+26"/>
        <source>Equalisation needs a multisine program; a waveform is replayed as it is.</source>
        <translation>Выравнивание возможно только для полигармонической программы; форма сигнала воспроизводится как есть.</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+53"/>
        <source>Equalisation</source>
        <translation>Выравнивание</translation>
    </message>
    <message>
        <location line="-47"/>
        <source>Trial runs of %1 s each…</source>
        <translation>Пробные прогоны по %1 с…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Trial run</source>
        <translation>Пробный прогон</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>trial %1</source>
        <translation>проба %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The trial run cannot start: %1.</source>
        <translation>Пробный прогон нельзя запустить: %1.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The trial run did not complete: %1</source>
        <translation>Пробный прогон не завершён: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The trial run recorded no stand feedback.</source>
        <translation>Пробный прогон не записал обратную связь стенда.</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>trial %1: level error up to %2 dB, phase error up to %3°</source>
        <translation>проба %1: ошибка уровня до %2 дБ, ошибка фазы до %3°</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>✔ equalised: the stand reproduces every harmonic within ±1 dB</source>
        <translation>✔ выровнено: стенд воспроизводит каждую гармонику в пределах ±1 дБ</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>✘ not within ±1 dB after %1 trial runs</source>
        <translation>✘ не в пределах ±1 дБ после %1 пробных прогонов</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/program_page_view.cpp" line="-4"/>
        <source>target</source>
        <translation>цель</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Row %1: &apos;%2&apos; is not a valid amplitude.</source>
        <translation>Строка %1: «%2» — недопустимое значение амплитуды.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Row %1: &apos;%2&apos; is not a valid phase.</source>
        <translation>Строка %1: «%2» — недопустимое значение фазы.</translation>
    </message>
    <message>
        <location line="+59"/>
        <source>angle %1° of ±%2° (%3 %)</source>
        <translation>угол %1° из ±%2° (%3 %)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>rate %1°/s of %2°/s (%3 %)</source>
        <translation>скорость %1°/с из %2°/с (%3 %)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>acceleration %1°/s² of %2°/s² (%3 %)</source>
        <translation>ускорение %1°/с² из %2°/с² (%3 %)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>band variances within %1 dB of the target</source>
        <translation>дисперсии в полосах в пределах %1 дБ от цели</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>crest factor %1</source>
        <translation>пик-фактор %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>amplitudes were scaled down to fit the limits</source>
        <translation>амплитуды уменьшены, чтобы уложиться в пределы</translation>
    </message>
</context>
<context>
    <name>rb::ui::ProtocolPage</name>
    <message>
        <location filename="../../ui/wizard/protocol_page.cpp" line="+32"/>
        <source>Sign the protocol</source>
        <translation>Подписание протокола</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Password of the lab&apos;s certificate database (%1):</source>
        <translation>Пароль базы сертификатов лаборатории (%1):</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Wrong password. Password of the lab&apos;s certificate database (%1):</source>
        <translation>Неверный пароль. Пароль базы сертификатов лаборатории (%1):</translation>
    </message>
    <message>
        <location line="+17"/>
        <location line="+172"/>
        <source>Protocol</source>
        <translation>Протокол</translation>
    </message>
    <message>
        <location line="-170"/>
        <source>The test protocol from the session: preview it, sign it with the lab&apos;s certificate and export it. Finish saves the session.</source>
        <translation>Протокол испытаний по данным сеанса: просмотрите его, подпишите сертификатом лаборатории и экспортируйте. «Готово» сохраняет сеанс.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Sign with the lab&apos;s certificate</source>
        <translation>Подписать сертификатом лаборатории</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Issue protocol</source>
        <translation>&amp;Выпустить протокол</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Export…</source>
        <translation>&amp;Экспорт…</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Authorised by</source>
        <translation>Утвердил</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Language</source>
        <translation>Язык</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>the protocol will say &quot;not stated&quot; in its place, and ISO/IEC 17025 7.8.2.1 requires it on every report.</source>
        <translation>в протоколе вместо этого будет «не указано», а ISO/IEC 17025 7.8.2.1 требует этих сведений в каждом отчёте.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The laboratory&apos;s name and address are not set (Settings → Lab…): %1</source>
        <translation>Не заданы наименование и адрес лаборатории (Настройки → Лаборатория…): %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The laboratory&apos;s name is not set (Settings → Lab…): %1</source>
        <translation>Не задано наименование лаборатории (Настройки → Лаборатория…): %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The laboratory&apos;s address is not set (Settings → Lab…): %1</source>
        <translation>Не задан адрес лаборатории (Настройки → Лаборатория…): %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Issue the protocol first.</source>
        <translation>Сначала выпустите протокол.</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>re-issued from the test wizard</source>
        <translation>перевыпущен из мастера испытаний</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Not issued: signing needs the password of the lab&apos;s certificate database.</source>
        <translation>Протокол не выпущен: для подписи нужен пароль базы сертификатов лаборатории.</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Issuing the protocol…</source>
        <translation>Выпуск протокола…</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Lab certificate</source>
        <translation>Сертификат лаборатории</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Password of the lab&apos;s certificate %1:</source>
        <translation>Пароль сертификата лаборатории %1:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Not issued: the password of the lab&apos;s certificate was not given.</source>
        <translation>Протокол не выпущен: пароль сертификата лаборатории не введён.</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/protocol_page_preview.cpp" line="+19"/>
        <source>conforms</source>
        <translation>соответствует</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>does not conform</source>
        <translation>не соответствует</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>inconclusive</source>
        <translation>не определено</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no statement</source>
        <translation>без заключения</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Protocol %1, %2 pages: %3</source>
        <translation>Протокол %1 (%2 стр.): %3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Statement of conformity: %1</source>
        <translation>Заключение о соответствии: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Deviation: %1</source>
        <translation>Отступление: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not signed.</source>
        <translation>Не подписан.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>✔ Signature valid, signed by %1</source>
        <translation>✔ Подпись действительна, подписал %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The certificate is a self-signed test certificate; the protocol says so.</source>
        <translation>Сертификат — самоподписанный тестовый; это указано в протоколе.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>✘ Signature NOT valid: %1</source>
        <translation>✘ Подпись НЕдействительна: %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+41"/>
        <location line="+4"/>
        <source>Export protocol</source>
        <translation>Экспорт протокола</translation>
    </message>
    <message>
        <location line="-44"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Exported to %1.</source>
        <translation>Экспортировано в %1.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Not exported: %1 is the protocol itself; choose another file.</source>
        <translation>Не экспортировано: %1 — это сам протокол; выберите другой файл.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The protocol could not be copied to %1.</source>
        <translation>Не удалось скопировать протокол в %1.</translation>
    </message>
</context>
<context>
    <name>rb::ui::QaSummaryChart</name>
    <message>
        <location filename="../../ui/plots/qa_summary_chart.cpp" line="+16"/>
        <source>Dynamic error σ of the listed sessions</source>
        <translation>Динамическая погрешность σ в списке сеансов</translation>
    </message>
    <message>
        <location line="+15"/>
        <location line="+14"/>
        <source>σ, °</source>
        <translation>σ, °</translation>
    </message>
</context>
<context>
    <name>rb::ui::RecordingPage</name>
    <message>
        <location filename="../../ui/wizard/recording_page.cpp" line="+28"/>
        <location filename="../../ui/wizard/recording_page_run.cpp" line="+135"/>
        <source>Recording</source>
        <translation>Запись</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stage 2: the stand reproduces the program while the sensor records on the same clock. The error PSD and σ are estimated live as the record grows.</source>
        <translation>Этап 2: стенд воспроизводит программу, датчик записывается по тем же часам. СПМ погрешности и σ оцениваются по мере записи.</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>&amp;Start</source>
        <translation>&amp;Пуск</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+136"/>
        <source>&amp;Pause view</source>
        <translation>&amp;Пауза графиков</translation>
    </message>
    <message>
        <location line="-133"/>
        <source>Freezes the live plots; the recording goes on</source>
        <translation>Останавливает обновление графиков; запись продолжается</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Abort</source>
        <translation>&amp;Прервать</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Stop when U(σ) is within ±</source>
        <translation>Остановить, когда U(σ) в пределах ±</translation>
    </message>
    <message>
        <location line="+32"/>
        <location line="+4"/>
        <source>time, s</source>
        <translation>время, с</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>angle, °</source>
        <translation>угол, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stand x</source>
        <translation>стенд x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sensor y</source>
        <translation>датчик y</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>error e = y − x, °</source>
        <translation>погрешность e = y − x, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>e</source>
        <translation>e</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+3"/>
        <source>frequency, Hz</source>
        <translation>частота, Гц</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>amplitude, °</source>
        <translation>амплитуда, °</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>error PSD, °²/Hz</source>
        <translation>СПМ погрешности, °²/Гц</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>record length, s</source>
        <translation>длина записи, с</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ and 95 % CI, °</source>
        <translation>σ и 95 % ДИ, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CI low</source>
        <translation>нижняя граница ДИ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CI high</source>
        <translation>верхняя граница ДИ</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Estimate and link health</source>
        <translation>Оценка и состояние связи</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>The recording is still running.</source>
        <translation>Запись ещё идёт.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start the recording; the results need it.</source>
        <translation>Запустите запись; она нужна для результатов.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Sealing the session file…</source>
        <translation>Опечатывание файла сеанса…</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;Resume view</source>
        <translation>&amp;Возобновить графики</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Stopped before the next part: %1</source>
        <translation>Остановлено перед следующей частью: %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Abort requested: the stand ramps down, the record is kept.</source>
        <translation>Запрошено прерывание: стенд плавно останавливается, запись сохраняется.</translation>
    </message>
    <message>
        <location line="-17"/>
        <source>aborted by the operator</source>
        <translation>прервано оператором</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/recording_page_run.cpp" line="-113"/>
        <location line="+50"/>
        <source>opening</source>
        <translation>подключение</translation>
    </message>
    <message>
        <location line="-49"/>
        <source>uploading the program</source>
        <translation>загрузка программы</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>pre-roll</source>
        <translation>предзапись</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>running</source>
        <translation>выполнение</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stopping</source>
        <translation>останов</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>done</source>
        <translation>готово</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>the stand started the run</source>
        <translation>стенд начал прогон</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the program finished</source>
        <translation>программа завершена</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the stand is at rest after a controlled stop</source>
        <translation>стенд остановлен после управляемой остановки</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the servo met an angle, rate or acceleration limit</source>
        <translation>сервопривод достиг ограничения по углу, скорости или ускорению</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the stand&apos;s watchdog: no command for over 1 s, ramping down</source>
        <translation>сторожевой таймер стенда: нет команд более 1 с, плавная остановка</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>emergency stop</source>
        <translation>аварийная остановка</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>drive fault, ramping down</source>
        <translation>неисправность привода, плавная остановка</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stand event %1: %2</source>
        <translation>событие стенда %1: %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>static heel</source>
        <translation>статический крен</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>regular roll</source>
        <translation>регулярная качка</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>irregular roll</source>
        <translation>нерегулярная качка</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>stand</source>
        <translation>стенд</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>health</source>
        <translation>состояние</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>link</source>
        <translation>связь</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>fault</source>
        <translation>неисправность</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>abort</source>
        <translation>прерывание</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>alarm</source>
        <translation>тревога</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>warning</source>
        <translation>предупреждение</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1 s  %2: %3</source>
        <translation>%1 с  %2: %3</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Part %1 of %2: %3</source>
        <translation>Часть %1 из %2: %3</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>dynamic error</source>
        <translation>динамическая погрешность</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The recording cannot start: %1.</source>
        <translation>Запись нельзя запустить: %1.</translation>
    </message>
    <message>
        <location line="+93"/>
        <source>elapsed %1, remaining %2</source>
        <translation>прошло %1, осталось %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>sensor %1 Hz: %2 good, %3 bad, %4 missing frames; stand %5 Hz, %6 gaps</source>
        <translation>датчик %1 Гц: кадров %2 верных, %3 ошибочных, %4 пропущенных; стенд %5 Гц, пропусков %6</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>ALARM at %1 s: %2</source>
        <translation>ТРЕВОГА на %1 с: %2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>WARNING at %1 s: %2</source>
        <translation>ПРЕДУПРЕЖДЕНИЕ на %1 с: %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>σ = %1° (95 % CI %2–%3°), bias %4°, after %5 s</source>
        <translation>σ = %1° (95 % ДИ %2–%3°), смещение %4°, через %5 с</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>error PSD</source>
        <translation>СПМ погрешности</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>target</source>
        <translation>цель</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>reproduced</source>
        <translation>воспроизведено</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>U(σ) is within ±%1 % of σ: stopping.</source>
        <translation>U(σ) в пределах ±%1 % от σ: остановка.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stopped automatically: the expanded uncertainty U(σ) is within ±%1 % of σ</source>
        <translation>остановлено автоматически: расширенная неопределённость U(σ) в пределах ±%1 % от σ</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>The instrument sent no HRM sentence during &quot;%1&quot;: the profile&apos;s criteria need its HRM (IEC 61162-1) beside the angle sentence. The parts left were not run.</source>
        <translation>Прибор не прислал ни одного предложения HRM во время «%1»: критериям профиля нужен его HRM (IEC 61162-1) наряду с предложением угла. Оставшиеся части не выполнялись.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>elapsed %1; the run has ended</source>
        <translation>прошло %1; прогон завершён</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>completed</source>
        <translation>завершён</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>interrupted</source>
        <translation>прерван</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>failed</source>
        <translation>сбой</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run %1.</source>
        <translation>Прогон: %1.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run %1: %2</source>
        <translation>Прогон: %1: %2</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>The run was interrupted (%1); the session keeps what was recorded.</source>
        <translation>Прогон прерван (%1); сеанс сохраняет записанное.</translation>
    </message>
</context>
<context>
    <name>rb::ui::RestPage</name>
    <message>
        <location filename="../../ui/wizard/rest_page.cpp" line="+18"/>
        <location filename="../../ui/wizard/rest_page_run.cpp" line="+73"/>
        <location line="+57"/>
        <source>Sensor at rest</source>
        <translation>Датчик в покое</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Optional, before stage 1: the stand holds still at 0° while the sensor is recorded. Its Allan deviation gives the noise terms (IEEE Std 952), and its slow wander enters the uncertainty budget of σ.</source>
        <translation>Необязательно, перед этапом 1: стенд неподвижен в 0°, пока записывается датчик. Его отклонение Аллана даёт составляющие шума (IEEE Std 952), а его медленное блуждание входит в бюджет неопределённости σ.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Rest record</source>
        <translation>Запись в покое</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Skip the rest step</source>
        <translation>Пропустить шаг покоя</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Record at rest</source>
        <translation>&amp;Записать в покое</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Stop</source>
        <translation>&amp;Стоп</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the rest record was stopped by the operator</source>
        <translation>запись в покое остановлена оператором</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Duration, min (device time)</source>
        <translation>Длительность, мин (время прибора)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>time, s</source>
        <translation>время, с</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>angle, °</source>
        <translation>угол, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sensor y</source>
        <translation>датчик y</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Record the sensor at rest, or skip the rest step.</source>
        <translation>Запишите датчик в покое или пропустите шаг покоя.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Noise term</source>
        <translation>Составляющая шума</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Value</source>
        <translation>Значение</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Unit</source>
        <translation>Единица</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>not supported by the data</source>
        <translation>данные не позволяют оценить</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>White angle noise N (slope −½)</source>
        <translation>Белый шум угла N (наклон −½)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>°·s^½</source>
        <translation>°·с^½</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bias instability B (slope 0)</source>
        <translation>Нестабильность смещения B (наклон 0)</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+6"/>
        <source>°</source>
        <translation>°</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>τ of the lowest deviation</source>
        <translation>τ наименьшего отклонения</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+6"/>
        <source>s</source>
        <translation>с</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>Random walk K (slope +½)</source>
        <translation>Случайное блуждание K (наклон +½)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>°/s^½</source>
        <translation>°/с^½</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lowest Allan deviation</source>
        <translation>Наименьшее отклонение Аллана</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Record</source>
        <translation>Запись</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sample rate</source>
        <translation>Частота отсчётов</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Hz</source>
        <translation>Гц</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/rest_page_run.cpp" line="-54"/>
        <source>sensor at rest</source>
        <translation>датчик в покое</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The rest record cannot start: %1.</source>
        <translation>Запись в покое не может начаться: %1.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Recording the sensor at rest…</source>
        <translation>Запись датчика в покое…</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>The rest record did not complete: %1</source>
        <translation>Запись в покое не завершена: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Computing the Allan deviation…</source>
        <translation>Вычисление отклонения Аллана…</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Allan deviation</source>
        <translation>Отклонение Аллана</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>the sensor at rest, before stage 1</source>
        <translation>датчик в покое, перед этапом 1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Allan deviation of %1 samples at %2 Hz; stored with the session.</source>
        <translation>Отклонение Аллана по %1 отсчётам при %2 Гц; сохранено в сессии.</translation>
    </message>
</context>
<context>
    <name>rb::ui::ResultsPage</name>
    <message>
        <location filename="../../ui/wizard/results_page.cpp" line="+24"/>
        <source>Results</source>
        <translation>Результаты</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The dynamic error from the session&apos;s raw data: its PSD, RMS σ with the 95 % confidence interval, bias, where it comes from, and the diagnostics.</source>
        <translation>Динамическая погрешность по исходным данным сеанса: её СПМ, СКО σ с 95 % доверительным интервалом, смещение, источники и диагностика.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>frequency, Hz</source>
        <translation>частота, Гц</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>error PSD, °²/Hz</source>
        <translation>СПМ погрешности, °²/Гц</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>none</source>
        <translation>нет</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Field trial</source>
        <translation>Натурные испытания</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>σ measured at sea</source>
        <translation>σ, измеренное в море</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Diagnostics</source>
        <translation>Диагностика</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Error PSD</source>
        <translation>СПМ погрешности</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Transfer function</source>
        <translation>Передаточная функция</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>In service</source>
        <translation>В эксплуатации</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>IMO MSC.363(92) criteria</source>
        <translation>Критерии IMO MSC.363(92)</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Analysing…</source>
        <translation>Анализ…</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>No result</source>
        <translation>Нет результата</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Analysis</source>
        <translation>Анализ</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/results_page_show.cpp" line="+18"/>
        <source>low-frequency drift</source>
        <translation>низкочастотный дрейф</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>high-frequency noise</source>
        <translation>высокочастотный шум</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>error PSD G(f)</source>
        <translation>СПМ погрешности G(f)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Welch cross-check</source>
        <translation>Контроль по Уэлчу</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>σ = %1°  (95 % CI %2–%3°)</source>
        <translation>σ = %1°  (95 % ДИ %2–%3°)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Expanded uncertainty of σ: U = %1° (k = %2 for 95 %, ν_eff = %3; u_c = %4°)</source>
        <translation>Расширенная неопределённость σ: U = %1° (коэффициент охвата k = %2 для 95 %, ν_eff = %3; u_c = %4°)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Bias (static error, removed): %1°</source>
        <translation>Смещение (статическая погрешность, исключена): %1°</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Offset at rest %1° (u = %2°, %3 s of rest); dynamic bias b = %4° (u = %5°)</source>
        <translation>Смещение в покое %1° (u = %2°, %3 с покоя); динамическое смещение b = %4° (u = %5°)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Total error √(b² + σ²) = %1° (u = %2°)</source>
        <translation>Полная погрешность √(b² + σ²) = %1° (u = %2°)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Error variance %1 °², %2 samples at %3 Hz over %4 s, M = %5 s (%6)</source>
        <translation>Дисперсия погрешности %1 °², %2 отсчётов при %3 Гц за %4 с, M = %5 с (%6)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Motion-correlated error: %1 of the variance (gain and phase errors); noise and drift: %2</source>
        <translation>Погрешность, связанная с движением: %1 дисперсии (ошибки усиления и фазы); шум и дрейф: %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Apparent latency: %1 ms</source>
        <translation>Кажущаяся задержка: %1 мс</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>In the working band %1–%2 Hz: σ = %3°; below %4, above %5</source>
        <translation>В рабочей полосе %1–%2 Гц: σ = %3°; ниже %4, выше %5</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cross-checks: sample RMS %1°, Welch %2°</source>
        <translation>Контроль: выборочное СКО %1°, по Уэлчу %2°</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The run was interrupted (%1): the result covers what was recorded.</source>
        <translation>Прогон прерван (%1): результат относится к записанному.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>slow part below %1 Hz (offset or drift): %2 of the variance</source>
        <translation>медленная составляющая ниже %1 Гц (смещение или дрейф): %2 дисперсии</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>peak at %1 Hz: %2 of the variance</source>
        <translation>пик на %1 Гц: %2 дисперсии</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>no flags raised</source>
        <translation>признаков нет</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Enter the σ of a sea trial to compare (the paper: 0.36° on the stand, 0.28° at sea against a fibre-optic INS).</source>
        <translation>Введите σ натурных испытаний для сравнения (в статье: 0,36° на стенде, 0,28° в море относительно волоконно-оптической ИНС).</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Stand σ %1° against sea-trial σ %2°: ratio %3 (the paper: 0.36 / 0.28 = 1.29)</source>
        <translation>σ на стенде %1° против σ в море %2°: отношение %3 (в статье: 0,36 / 0,28 = 1,29)</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/results_page_imo.cpp" line="+18"/>
        <source>heel angle</source>
        <translation>угол крена</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll period</source>
        <translation>период качки</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll amplitude to port</source>
        <translation>амплитуда на ЛБ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll amplitude to starboard</source>
        <translation>амплитуда на ПБ</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>pass</source>
        <translation>годен</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>fail</source>
        <translation>не годен</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>no statement</source>
        <translation>нет заключения</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>criterion</source>
        <translation>критерий</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>readings</source>
        <translation>отсчёты</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>max
error</source>
        <translation>макс.
погр.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS
error</source>
        <translation>СКЗ
погр.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>binding
error</source>
        <translation>опред.
погр.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>limit</source>
        <translation>предел</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>U
(k = 2)</source>
        <translation>U
(k = 2)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>decision</source>
        <translation>решение</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>No criteria: %1</source>
        <translation>Нет критериев: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source> s</source>
        <translation> с</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Dynamic error of the heel in the irregular roll (the paper&apos;s method): σ = %1° (U = %2°)</source>
        <translation>Динамическая погрешность крена при нерегулярной качке (метод статьи): σ = %1° (U = %2°)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Limit and U at the binding reading (the one nearest to, or furthest past, its limit); decision rule: %1.</source>
        <translation>Предел и U при определяющем отсчёте (ближайшем к своему пределу или дальше всех за него); правило принятия решения: %1.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>guarded acceptance (ILAC-G8)</source>
        <translation>защищённая приёмка (ILAC-G8)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>simple acceptance</source>
        <translation>простая приёмка</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/results_page_prediction.cpp" line="+20"/>
        <source>%1 m</source>
        <translation>%1 м</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>not given</source>
        <translation>не задано</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>No prediction in service: no operating condition was chosen on the conditions page.</source>
        <translation>Прогноза в эксплуатации нет: на странице условий не выбраны условия эксплуатации.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Predicting the error in service…</source>
        <translation>Прогноз погрешности в эксплуатации…</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>No prediction in service: %1</source>
        <translation>Прогноза в эксплуатации нет: %1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Prediction in service — an opinion and interpretation (ISO/IEC 17025 7.8.7), not a measurement result.</source>
        <translation>Прогноз в эксплуатации — мнение и интерпретация (ISO/IEC 17025 7.8.7), а не результат измерения.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Operating condition: %1</source>
        <translation>Условия эксплуатации: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Its roll: RMS %1, peak period %2 s</source>
        <translation>Их качка: СКЗ %1, пиковый период %2 с</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Predicted σ in service = %1 ± %2 (U, k = %3)</source>
        <translation>Прогноз σ в эксплуатации = %1 ± %2 (U, k = %3)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Of it: from the motion %1, from the noise %2</source>
        <translation>Из неё: от движения %1, от шума %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>H(f) of run %1 covers %2–%3 Hz</source>
        <translation>H(f) прогона %1 охватывает %2–%3 Гц</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>⚠ %1 % of the roll&apos;s variance lies outside that band: not extrapolated, not in the prediction.</source>
        <translation>⚠ %1 % дисперсии качки лежит вне этой полосы: не экстраполируется и не входит в прогноз.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>All of the roll&apos;s variance lies inside that band.</source>
        <translation>Вся дисперсия качки лежит в этой полосе.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>⚠ The linearity table shows K changing with amplitude beyond its uncertainty (at %1 s, K spread %2): the linear prediction is approximate, by up to about %3.</source>
        <translation>⚠ Таблица линейности показывает изменение K с амплитудой сверх его неопределённости (при %1 с, разброс K %2): линейный прогноз приближён, примерно до %3.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Lever arm: on the stand %1, on the ship %2</source>
        <translation>Плечо: на стенде %1, на судне %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>H moved from the stand&apos;s lever arm to the ship&apos;s.</source>
        <translation>H пересчитана с плеча на стенде на плечо на судне.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>H not moved (both lever arms are needed): the sensor is assumed mounted on the ship as on the stand.</source>
        <translation>H не пересчитана (нужны оба плеча): предполагается, что датчик установлен на судне так же, как на стенде.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The paper&apos;s comparison:</source>
        <translation>Сравнение, как в статье:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ on the stand %1 (U %2)</source>
        <translation>σ на стенде %1 (U %2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ predicted for the condition %1 (U %2)</source>
        <translation>σ, прогнозируемая для условий, %1 (U %2)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>σ of the sea trial %1 (U not given: 0 in E_n)</source>
        <translation>σ морского испытания %1 (U не задана: 0 в E_n)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>σ of the sea trial: enter it beside, under Field trial.</source>
        <translation>σ морского испытания: введите её рядом, в разделе «Натурные испытания».</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>E_n stand–prediction %1</source>
        <translation>E_n стенд–прогноз %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>E_n prediction–sea trial %1, stand–sea trial %2</source>
        <translation>E_n прогноз–морское испытание %1, стенд–морское испытание %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Predicted for the condition: σ %1° (U %2°)</source>
        <translation>Прогноз для условий: σ %1° (U %2°)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Prediction in service</source>
        <translation>Прогноз в эксплуатации</translation>
    </message>
</context>
<context>
    <name>rb::ui::RunController</name>
    <message>
        <location filename="../../ui/wizard/run_controller.cpp" line="+58"/>
        <source>another run is live</source>
        <translation>уже идёт другой прогон</translation>
    </message>
</context>
<context>
    <name>rb::ui::SessionBrowser</name>
    <message>
        <location filename="../../ui/browser/session_browser.cpp" line="+40"/>
        <source>Folder…</source>
        <translation>Папка…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Session folder</source>
        <translation>Папка сеансов</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Filter: device, serial, verdict…</source>
        <translation>Фильтр: устройство, номер, заключение…</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Local folder</source>
        <translation>Локальная папка</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Archive</source>
        <translation>Архив</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Push to archive</source>
        <translation>Отправить в &amp;архив</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Open</source>
        <translation>&amp;Открыть</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Compare two</source>
        <translation>&amp;Сравнить два</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Verify</source>
        <translation>&amp;Проверить</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Folder</source>
        <translation>Папка</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Source</source>
        <translation>Источник</translation>
    </message>
    <message>
        <location line="+27"/>
        <location line="+7"/>
        <source>Open session</source>
        <translation>Открыть сеанс</translation>
    </message>
    <message>
        <location line="-7"/>
        <location line="+7"/>
        <source>Select a session in the table first.</source>
        <translation>Сначала выберите сеанс в таблице.</translation>
    </message>
    <message>
        <location filename="../../ui/browser/session_browser_actions.cpp" line="+30"/>
        <source>%1 (%2, rev. %3)</source>
        <translation>%1 (%2, ред. %3)</translation>
    </message>
    <message>
        <location line="+12"/>
        <location line="+36"/>
        <source>Compare</source>
        <translation>Сравнение</translation>
    </message>
    <message>
        <location line="-36"/>
        <source>Select exactly two sessions to compare.</source>
        <translation>Выберите ровно два сеанса для сравнения.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Error PSDs compared</source>
        <translation>Сравнение СПМ погрешности</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>frequency, Hz</source>
        <translation>частота, Гц</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>error PSD, °²/Hz</source>
        <translation>СПМ погрешности, °²/Гц</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: σ %2°</source>
        <translation>%1: σ %2°</translation>
    </message>
    <message>
        <location filename="../../ui/browser/session_browser_verify.cpp" line="+18"/>
        <source>lab&apos;s signature holds (%1, %2; %3)</source>
        <translation>подпись лаборатории действительна (%1, %2; %3)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>lab&apos;s signature does NOT hold (%1, %2): %3</source>
        <translation>подпись лаборатории НЕдействительна (%1, %2): %3</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>chunks, audit chain and seal intact</source>
        <translation>блоки данных, журнал аудита и печать целы</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+43"/>
        <source>carries no signature of the lab (keyless checks only)</source>
        <translation>подписи лаборатории нет (выполнены только проверки без ключа)</translation>
    </message>
    <message>
        <location line="-36"/>
        <source>signature valid (%1; %2)</source>
        <translation>подпись действительна (%1; %2)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the session&apos;s data differs from the data this protocol was computed from: the protocol names no session data (an older protocol)</source>
        <translation>данные сеанса отличаются от данных, по которым рассчитан этот протокол: протокол не указывает данные сеанса (протокол прежней версии)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the data this protocol was computed from (content digest %1 through analysis %2)</source>
        <translation>данные, по которым составлен этот протокол (дайджест содержимого %1 с учётом анализов по № %2 включительно)</translation>
    </message>
    <message>
        <location line="+37"/>
        <location line="+12"/>
        <source>Verify</source>
        <translation>Проверка</translation>
    </message>
    <message>
        <location line="-12"/>
        <source>Select the sessions to verify.</source>
        <translation>Выберите сеансы для проверки.</translation>
    </message>
    <message>
        <location line="-58"/>
        <source>session DAMAGED</source>
        <translation>сеанс ПОВРЕЖДЁН</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>signature NOT valid: %1</source>
        <translation>подпись НЕдействительна: %1</translation>
    </message>
    <message>
        <location filename="../../ui/browser/session_browser_archive.cpp" line="+38"/>
        <source>Push to archive</source>
        <translation>Отправка в архив</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Select local sessions to push first.</source>
        <translation>Сначала выберите локальные сеансы для отправки.</translation>
    </message>
</context>
<context>
    <name>rb::ui::SessionTableModel</name>
    <message>
        <location filename="../../ui/browser/session_table_model.cpp" line="+73"/>
        <source>unreadable</source>
        <translation>не читается</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>pass</source>
        <translation>соответствует</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>fail</source>
        <translation>не соответствует</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>no statement</source>
        <translation>нет заключения</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>no protocol</source>
        <translation>нет протокола</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>signed (%1)</source>
        <translation>подписан (%1)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>unsigned</source>
        <translation>не подписан</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Device</source>
        <translation>Устройство</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Serial</source>
        <translation>Зав. №</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Date</source>
        <translation>Дата</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>σ, °</source>
        <translation>σ, °</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Verdict</source>
        <translation>Заключение</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Signature</source>
        <translation>Подпись</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>File</source>
        <translation>Файл</translation>
    </message>
</context>
<context>
    <name>rb::ui::SessionView</name>
    <message>
        <location filename="../../ui/browser/session_view.cpp" line="+51"/>
        <source>linearity</source>
        <translation>линейность</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>dynamic</source>
        <translation>динамический</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>trial</source>
        <translation>пробный</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>at rest</source>
        <translation>в покое</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>other</source>
        <translation>другой</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>running</source>
        <translation>идёт</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>completed</source>
        <translation>завершён</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>interrupted</source>
        <translation>прерван</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>failed</source>
        <translation>сбой</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>frequency, Hz</source>
        <translation>частота, Гц</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>error PSD, °²/Hz</source>
        <translation>СПМ погрешности, °²/Гц</translation>
    </message>
    <message>
        <location line="+11"/>
        <source> s</source>
        <translation> с</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>by the rule</source>
        <translation>по правилу</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Re-analyse</source>
        <translation>&amp;Повторный анализ</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Verify</source>
        <translation>&amp;Проверить</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Lag window</source>
        <translation>Корреляционное окно</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Maximum lag</source>
        <translation>Максимальный сдвиг</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Analysis revisions (checked: on the plot)</source>
        <translation>Редакции анализа (отмеченные — на графике)</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Reading %1…</source>
        <translation>Чтение %1…</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Open session</source>
        <translation>Открыть сеанс</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>rev. %1: σ = %2°, %3, %4 — %5</source>
        <translation>ред. %1: σ = %2°, %3, %4 — %5</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>first analysis</source>
        <translation>первый анализ</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>rev. %1: σ %2°</source>
        <translation>ред. %1: σ %2°</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>serial %1</source>
        <translation>зав. № %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>firmware %1</source>
        <translation>прошивка %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>operator %1</source>
        <translation>оператор %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>customer %1</source>
        <translation>заказчик %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>lab %1</source>
        <translation>лаборатория %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 m</source>
        <translation>%1 м</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>not given</source>
        <translation>не задано</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lever arm (height above the roll axis): on the stand %1, on the ship %2</source>
        <translation>Плечо (высота над осью качки): на стенде %1, на судне %2</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%1 — %2</source>
        <translation>%1 — %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (%2) %3</source>
        <translation>%1 (%2) %3</translation>
    </message>
    <message>
        <location line="-8"/>
        <source>Created %1 with RollBench %2 (%3)</source>
        <translation>Создан %1 в RollBench %2 (%3)</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Runs</source>
        <translation>Прогоны</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Interrupted, failed or unfinished attempts</source>
        <translation>Прерванные, неудачные или незавершённые попытки</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>σ = %1° (95 % CI %2–%3°), bias %4°, revision %5</source>
        <translation>σ = %1° (95 % ДИ %2–%3°), смещение %4°, редакция %5</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>No dynamic result stored.</source>
        <translation>Результат динамического анализа не сохранён.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Integrity: no problem found on opening.</source>
        <translation>Целостность: при открытии проблем не найдено.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Integrity: %1 problem(s) found.</source>
        <translation>Целостность: найдено проблем: %1.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Protocol %1 issued %2 — %3</source>
        <translation>Протокол %1 выпущен %2 — %3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>signed by %1</source>
        <translation>подписал %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>unsigned</source>
        <translation>не подписан</translation>
    </message>
    <message>
        <location filename="../../ui/browser/session_view_actions.cpp" line="+11"/>
        <location line="+39"/>
        <source>Re-analyse</source>
        <translation>Повторный анализ</translation>
    </message>
    <message>
        <location line="-39"/>
        <source>The session has no dynamic run to re-analyse.</source>
        <translation>В сеансе нет динамического прогона для повторного анализа.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>QA re-analysis: %1 window, M %2 s</source>
        <translation>Повторный анализ ОТК: окно %1, M %2 с</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>QA re-analysis: %1 window, M by the rule</source>
        <translation>Повторный анализ ОТК: окно %1, M по правилу</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Re-analysing…</source>
        <translation>Повторный анализ…</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Revision %1: σ = %2°</source>
        <translation>Редакция %1: σ = %2°</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Session verified: chunks, audit chain and seal are intact.</source>
        <translation>Сеанс проверен: блоки данных, журнал аудита и печать целы.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session damaged:
%1</source>
        <translation>Сеанс повреждён:
%1</translation>
    </message>
</context>
<context>
    <name>rb::ui::SettingsForm</name>
    <message>
        <location filename="../../ui/common/settings_form.cpp" line="+48"/>
        <source>(from the preset)</source>
        <translation>(из предустановки)</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>from the preset</source>
        <translation>из предустановки</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1, %2:</source>
        <translation>%1, %2:</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Developer settings</source>
        <translation>Настройки разработчика</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>%1 is empty: enter a number.</source>
        <translation>%1 не заполнено: введите число.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: &quot;%2&quot; is not a number.</source>
        <translation>%1: «%2» — не число.</translation>
    </message>
</context>
<context>
    <name>rb::ui::SetupPage</name>
    <message>
        <location filename="../../ui/wizard/setup_page.cpp" line="+39"/>
        <source>Test setup</source>
        <translation>Подготовка испытания</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The device under test, who tests it for whom, the conditions, and where the stand and the sensor are connected. Fields marked * are required.</source>
        <translation>Испытуемое изделие, кто испытывает и для кого, условия, подключение стенда и датчика. Поля, отмеченные *, обязательны.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Device under test</source>
        <translation>Испытуемое изделие</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>electronic inclinometer</source>
        <translation>электронный инклинометр</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>MEMS gyro vertical</source>
        <translation>МЭМС-гировертикаль</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>magnetic compass</source>
        <translation>магнитный компас</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>inertial measurement unit</source>
        <translation>инерциальный измерительный блок</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>no visible damage</source>
        <translation>видимых повреждений нет</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+6"/>
        <location line="+2"/>
        <source>not specified</source>
        <translation>не задан</translation>
    </message>
    <message>
        <location line="-7"/>
        <location line="+1"/>
        <location line="+92"/>
        <location line="+2"/>
        <source> Hz</source>
        <translation> Гц</translation>
    </message>
    <message>
        <location line="-87"/>
        <source>Model</source>
        <translation>Модель</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Serial number</source>
        <translation>Заводской номер</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Type</source>
        <translation>Тип</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Firmware</source>
        <translation>Прошивка</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Manufacturer</source>
        <translation>Изготовитель</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Condition on receipt</source>
        <translation>Состояние при поступлении</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Specified σ limit</source>
        <translation>Допуск на σ</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Working band</source>
        <translation>Рабочая полоса</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Operator, customer and conditions</source>
        <translation>Оператор, заказчик и условия</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Operator</source>
        <translation>Оператор</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Customer</source>
        <translation>Заказчик</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Customer address</source>
        <translation>Адрес заказчика</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Temperature</source>
        <translation>Температура</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Humidity</source>
        <translation>Влажность</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Notes</source>
        <translation>Примечания</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Stand, sensor and session</source>
        <translation>Стенд, датчик и сеанс</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Dynamic error (the paper&apos;s method)</source>
        <translation>Динамическая погрешность (метод статьи)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>IMO MSC.363(92) inclinometer (imo-msc363)</source>
        <translation>Креномер IMO MSC.363(92) (imo-msc363)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Test type</source>
        <translation>Вид испытания</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&quot;sim&quot; is the built-in simulated stand; else a serial port</source>
        <translation>«sim» — встроенный симулятор стенда; иначе последовательный порт</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;sim&quot; is the built-in simulated sensor; else a serial port</source>
        <translation>«sim» — встроенный симулятор датчика; иначе последовательный порт</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Simulators only: device time runs this much faster</source>
        <translation>Только для симуляторов: время устройства идёт во столько раз быстрее</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stand settings…</source>
        <translation>Настройки стенда…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor settings…</source>
        <translation>Настройки датчика…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Test connection</source>
        <translation>&amp;Проверить связь</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Session folder</source>
        <translation>Папка сеансов</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stand</source>
        <translation>Стенд</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sensor</source>
        <translation>Датчик</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor format</source>
        <translation>Формат датчика</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Simulated sensor</source>
        <translation>Симулятор датчика</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor rate</source>
        <translation>Частота датчика</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stand feedback rate</source>
        <translation>Частота обратной связи стенда</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time compression</source>
        <translation>Ускорение времени</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>demo</source>
        <translation>демо</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Demo operator</source>
        <translation>Демо-оператор</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Demo customer</source>
        <translation>Демо-заказчик</translation>
    </message>
    <message>
        <location line="+54"/>
        <source>simulated stand</source>
        <translation>симулятор стенда</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>The working band&apos;s upper edge must lie above its lower edge.</source>
        <translation>Верхняя граница рабочей полосы должна быть выше нижней.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Another test is still open; finish or cancel it first.</source>
        <translation>Другое испытание ещё открыто; сначала завершите или отмените его.</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+24"/>
        <source>Session file</source>
        <translation>Файл сеанса</translation>
    </message>
    <message>
        <location line="-21"/>
        <source>Cannot create the folder %1.</source>
        <translation>Не удалось создать папку %1.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Creating the session file…</source>
        <translation>Создание файла сеанса…</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/setup_page_devices.cpp" line="+17"/>
        <source>Connecting…</source>
        <translation>Подключение…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Connected.</source>
        <translation>Подключено.</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+6"/>
        <source>Not connected.</source>
        <translation>Не подключено.</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Test connection</source>
        <translation>Проверка связи</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Device settings</source>
        <translation>Настройки устройств</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Stand settings</source>
        <translation>Настройки стенда</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Sensor settings</source>
        <translation>Настройки датчика</translation>
    </message>
</context>
<context>
    <name>rb::ui::StandLimitsBox</name>
    <message>
        <location filename="../../ui/wizard/stand_limits_box.cpp" line="+12"/>
        <source>Stand limits</source>
        <translation>Пределы стенда</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> °/s</source>
        <translation> °/с</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> °/s²</source>
        <translation> °/с²</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+1"/>
        <source> Hz</source>
        <translation> Гц</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Angle</source>
        <translation>Угол</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rate</source>
        <translation>Скорость</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Acceleration</source>
        <translation>Ускорение</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Band</source>
        <translation>Полоса</translation>
    </message>
</context>
<context>
    <name>rb::ui::StripChart</name>
    <message>
        <location filename="../../ui/plots/strip_chart.cpp" line="+14"/>
        <source>time, s</source>
        <translation>время, с</translation>
    </message>
</context>
<context>
    <name>rb::ui::TestWizard</name>
    <message>
        <location filename="../../ui/wizard/test_wizard.cpp" line="+27"/>
        <source>New test</source>
        <translation>Новое испытание</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Test stopped</source>
        <translation>Испытание остановлено</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>the test&apos;s window was closed</source>
        <translation>окно испытания закрыто</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>The stand ramps down under control and the session keeps what was recorded.</source>
        <translation>Стенд плавно останавливается под контролем, а в сеансе сохраняется всё записанное.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>A run of the stand is live. Stop it and go back? %1</source>
        <translation>Идёт прогон стенда. Остановить его и вернуться назад? %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A run of the stand is live. Stop it and cancel the test? %1</source>
        <translation>Идёт прогон стенда. Остановить его и отменить испытание? %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>A run of the stand is live. Stop it and close RollBench? %1</source>
        <translation>Идёт прогон стенда. Остановить его и закрыть RollBench? %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>stopped by the operator (go back)</source>
        <translation>остановлено оператором (возврат назад)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stopped by the operator (cancel the test)</source>
        <translation>остановлено оператором (отмена испытания)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>stopped by the operator (close RollBench)</source>
        <translation>остановлено оператором (закрытие RollBench)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Stop the run</source>
        <translation>Остановка прогона</translation>
    </message>
</context>
<context>
    <name>rb::ui::TransferView</name>
    <message>
        <location filename="../../ui/plots/transfer_view.cpp" line="+16"/>
        <location line="+6"/>
        <source>frequency, Hz</source>
        <translation>частота, Гц</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>|H|, γ²</source>
        <translation>|H|, γ²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>gain |H|</source>
        <translation>усиление |H|</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>coherence γ²</source>
        <translation>когерентность γ²</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>phase of H, °</source>
        <translation>фаза H, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>phase</source>
        <translation>фаза</translation>
    </message>
</context>
<context>
    <name>rb::ui::UserMessage</name>
    <message>
        <location filename="../../ui/common/user_message.cpp" line="+19"/>
        <source>The program&apos;s peak angle is %1 times the stand&apos;s angle limit (%2 dB over).</source>
        <translation>Пиковый угол программы в %1 раза больше предела стенда по углу (превышение %2 дБ).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The program&apos;s peak rate is %1 times the stand&apos;s rate limit (%2 dB over).</source>
        <translation>Пиковая скорость программы в %1 раза больше предела стенда по скорости (превышение %2 дБ).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The program&apos;s peak acceleration is %1 times the stand&apos;s acceleration limit (%2 dB over).</source>
        <translation>Пиковое ускорение программы в %1 раза больше предела стенда по ускорению (превышение %2 дБ).</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 Scaling the amplitudes down is not allowed: raise the stand&apos;s limits or allow scaling.</source>
        <translation>%1 Уменьшение амплитуд запрещено: расширьте пределы стенда или разрешите масштабирование.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 Scaling may take off at most %2 dB: the target is beyond this stand.</source>
        <translation>%1 Масштабирование может снизить уровень не более чем на %2 дБ: цель недостижима для этого стенда.</translation>
    </message>
</context>
<context>
    <name>rb::ui::VerdictBanner</name>
    <message>
        <location filename="../../ui/common/verdict_banner.cpp" line="+16"/>
        <source>guarded acceptance, w = U</source>
        <translation>приёмка с защитной полосой, w = U</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>simple acceptance, w = 0</source>
        <translation>простая приёмка, w = 0</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>σ = %1° with U = %2° is within the tolerance T = %3° (%4).</source>
        <translation>σ = %1° при U = %2° не выходит за допуск T = %3° (%4).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>σ = %1° with U = %2° exceeds the tolerance T = %3° (%4).</source>
        <translation>σ = %1° при U = %2° превышает допуск T = %3° (%4).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The tolerance T = %3° lies within σ ± U = %1° ± %2° (%4).</source>
        <translation>Допуск T = %3° лежит внутри σ ± U = %1° ± %2° (%4).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Heel angle</source>
        <translation>Угол крена</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll period</source>
        <translation>Период качки</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Roll amplitude to port</source>
        <translation>Амплитуда качки на левый борт</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll amplitude to starboard</source>
        <translation>Амплитуда качки на правый борт</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> s</source>
        <translation> с</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 fails: error %2 against the limit %3 (U = %4).</source>
        <translation>%1 не выполнен: погрешность %2 при пределе %3 (U = %4).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: no statement, error %2 against the limit %3 (U = %4).</source>
        <translation>%1: заключение невозможно, погрешность %2 при пределе %3 (U = %4).</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The %1 criteria could not be evaluated: %2</source>
        <translation>Критерии %1 не удалось оценить: %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Every %1 criterion passes: heel angle, roll period, roll amplitudes.</source>
        <translation>Все критерии %1 выполнены: угол крена, период качки, амплитуды качки.</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>PASS</source>
        <translation>СООТВЕТСТВУЕТ</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>FAIL</source>
        <translation>НЕ СООТВЕТСТВУЕТ</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>NO STATEMENT</source>
        <translation>НЕТ ЗАКЛЮЧЕНИЯ</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The session file failed its integrity check.</source>
        <translation>Файл сеанса не прошёл проверку целостности.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No dynamic-error result is recorded.</source>
        <translation>Результат по динамической погрешности не записан.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The linearity stage failed: the channel is not linear.</source>
        <translation>Этап линейности не пройден: канал нелинеен.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The dynamic run did not complete.</source>
        <translation>Динамический прогон не завершён.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No tolerance is specified for the item.</source>
        <translation>Допуск для объекта не задан.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No linearity stage is recorded.</source>
        <translation>Этап линейности не записан.</translation>
    </message>
</context>
<context>
    <name>rb::ui::WizardPage</name>
    <message>
        <location filename="../../ui/wizard/wizard_page.cpp" line="+71"/>
        <source>Required</source>
        <translation>Обязательное поле</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Please fill in the required fields: %1.</source>
        <translation>Заполните обязательные поля: %1.</translation>
    </message>
</context>
</TS>
