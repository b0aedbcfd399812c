<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en" sourcelanguage="en">
<context>
    <name>rb::hw::AngleSensor</name>
    <message>
        <location filename="../../hardware/drivers/angle_sensor.cpp" line="+18"/>
        <source>frames</source>
        <translation>frames</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 %2 sentences</source>
        <translation>%1 %2 sentences</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 %2</source>
        <translation>%1 %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 bad frames</source>
        <translation>%1 bad frames</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 good frames</source>
        <translation>%1 good frames</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>nothing</source>
        <translation>nothing</translation>
    </message>
</context>
<context>
    <name>rb::hw::RecorderWorker</name>
    <message>
        <location filename="../../hardware/recorder/recorder_health.cpp" line="+32"/>
        <source>RUN sent at %1 s of the recording</source>
        <translation>RUN sent at %1 s of the recording</translation>
    </message>
    <message>
        <location line="+30"/>
        <source>no accepted sensor frame within %1 s: expected %2; received %3</source>
        <translation>no accepted sensor frame within %1 s: expected %2; received %3</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>no stand feedback within %1 s of FEED</source>
        <translation>no stand feedback within %1 s of FEED</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>no sensor frame for %1 s</source>
        <translation>no sensor frame for %1 s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>no stand feedback for %1 s</source>
        <translation>no stand feedback for %1 s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 bad frames of %2</source>
        <translation>%1 bad frames of %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>flat-lined sensor: its output has stayed at %1° for %2 s while the stand moved through %3°; the record of this run is worthless</source>
        <translation>flat-lined sensor: its output has stayed at %1° for %2 s while the stand moved through %3°; the record of this run is worthless</translation>
    </message>
    <message>
        <location filename="../../hardware/recorder/recorder_stop.cpp" line="+29"/>
        <source>planned end of the program: %1</source>
        <translation>planned end of the program: %1</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>%1 (the stand did not confirm the emergency stop)</source>
        <translation>%1 (the stand did not confirm the emergency stop)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the stand did not report STOPPING within %1 s of STOP</source>
        <translation>the stand did not report STOPPING within %1 s of STOP</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the stand did not reach rest within the stop ramp + %1 s</source>
        <translation>the stand did not reach rest within the stop ramp + %1 s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>%1: ESTOP</source>
        <translation>%1: ESTOP</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1; %2: emergency stop</source>
        <translation>%1; %2: emergency stop</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>no device data was recorded</source>
        <translation>no device data was recorded</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no stand feedback was recorded</source>
        <translation>no stand feedback was recorded</translation>
    </message>
    <message>
        <location filename="../../hardware/recorder/recorder_worker.cpp" line="+31"/>
        <source>the recorder was closed during the test: emergency stop</source>
        <translation>the recorder was closed during the test: emergency stop</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the recorder was closed during the test</source>
        <translation>the recorder was closed during the test</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>stand link lost: %1</source>
        <translation>stand link lost: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>sensor link lost: %1</source>
        <translation>sensor link lost: %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>a late reply to %1 was ignored: %2</source>
        <translation>a late reply to %1 was ignored: %2</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>both streams are live after %1 s</source>
        <translation>both streams are live after %1 s</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>feedback lines lost: %1</source>
        <translation>feedback lines lost: %1</translation>
    </message>
    <message>
        <location filename="../../hardware/recorder/recorder_alarms.cpp" line="+21"/>
        <source>reversed sensor: over the last %1 s its output ran against the stand&apos;s angle (correlation %2) while the stand moved through %3°; check the sensor&apos;s sign and axis mapping; the record of this run is worthless</source>
        <translation>reversed sensor: over the last %1 s its output ran against the stand&apos;s angle (correlation %2) while the stand moved through %3°; check the sensor&apos;s sign and axis mapping; the record of this run is worthless</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the sensor does not follow the stand: over the last %1 s its output explains %2 % of the stand&apos;s motion (at the best lag, %3 s; the alarm is below %4 %) while the stand moved through %5°; the sensor may be on the wrong axis, detached or wrongly mapped; the record of this run is worthless</source>
        <translation>the sensor does not follow the stand: over the last %1 s its output explains %2 % of the stand&apos;s motion (at the best lag, %3 s; the alarm is below %4 %) while the stand moved through %5°; the sensor may be on the wrong axis, detached or wrongly mapped; the record of this run is worthless</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>gross tracking error: over the last %1 s the stand&apos;s angle departed from its program by %2 % of the program&apos;s RMS (%3° against %4°; the run stops above %5 %); the stand is not reproducing its program and the record of this run is worthless</source>
        <translation>gross tracking error: over the last %1 s the stand&apos;s angle departed from its program by %2 % of the program&apos;s RMS (%3° against %4°; the run stops above %5 %); the stand is not reproducing its program and the record of this run is worthless</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>tracking error: over the last %1 s the stand&apos;s angle departed from its program by %2 % of the program&apos;s RMS (%3° against %4°; a warning above %5 %)</source>
        <translation>tracking error: over the last %1 s the stand&apos;s angle departed from its program by %2 % of the program&apos;s RMS (%3° against %4°; a warning above %5 %)</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>nearing a stand limit: the stand&apos;s angle reached %1°, %2 % of its limit of %3°</source>
        <translation>nearing a stand limit: the stand&apos;s angle reached %1°, %2 % of its limit of %3°</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>nearing a stand limit: the stand&apos;s rate reached %1°/s, %2 % of its limit of %3°/s</source>
        <translation>nearing a stand limit: the stand&apos;s rate reached %1°/s, %2 % of its limit of %3°/s</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>nearing a stand limit: the stand&apos;s acceleration reached %1°/s², %2 % of its limit of %3°/s²</source>
        <translation>nearing a stand limit: the stand&apos;s acceleration reached %1°/s², %2 % of its limit of %3°/s²</translation>
    </message>
</context>
<context>
    <name>rb::hw::SerialSensor</name>
    <message>
        <location filename="../../hardware/drivers/serial_sensor.cpp" line="+118"/>
        <source>serial error</source>
        <translation>serial error</translation>
    </message>
</context>
<context>
    <name>rb::hw::SerialStand</name>
    <message>
        <location filename="../../hardware/drivers/serial_stand.cpp" line="+88"/>
        <source>the stand answered LIM? with &apos;%1&apos;</source>
        <translation>the stand answered LIM? with &apos;%1&apos;</translation>
    </message>
    <message>
        <location line="+73"/>
        <source>program refused: %1</source>
        <translation>program refused: %1</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>program uploaded</source>
        <translation>program uploaded</translation>
    </message>
    <message>
        <location line="+146"/>
        <source>no reply to %1</source>
        <translation>no reply to %1</translation>
    </message>
</context>
<context>
    <name>rb::hw::SessionStoreWorker</name>
    <message>
        <location filename="../../hardware/recorder/session_store_worker.cpp" line="+47"/>
        <location line="+169"/>
        <source>The session file failed while %1: %2</source>
        <translation>The session file failed while %1: %2</translation>
    </message>
    <message>
        <location line="-153"/>
        <source>creating it</source>
        <translation>creating it</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>storing the test&apos;s details</source>
        <translation>storing the test&apos;s details</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>starting a run</source>
        <translation>starting a run</translation>
    </message>
    <message>
        <location line="+18"/>
        <location line="+29"/>
        <source>recording samples</source>
        <translation>recording samples</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>writing the audit trail</source>
        <translation>writing the audit trail</translation>
    </message>
    <message>
        <location line="+24"/>
        <source>a fault was injected</source>
        <translation>a fault was injected</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>storing an analysis</source>
        <translation>storing an analysis</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>closing it</source>
        <translation>closing it</translation>
    </message>
</context>
<context>
    <name>rb::hw::Settings</name>
    <message>
        <location filename="../../hardware/drivers/settings.cpp" line="+49"/>
        <source>%1 must be greater than 0.</source>
        <translation>%1 must be greater than 0.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 must not be negative.</source>
        <translation>%1 must not be negative.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 must not be 0.</source>
        <translation>%1 must not be 0.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>%1 is not a number.</source>
        <translation>%1 is not a number.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1 must be between %2 and %3.</source>
        <translation>%1 must be between %2 and %3.</translation>
    </message>
    <message>
        <location filename="../../hardware/drivers/sensor_settings.cpp" line="+20"/>
        <source>Output format</source>
        <translation>Output format</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>docs/sensor-formats.md</source>
        <translation>docs/sensor-formats.md</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Swap roll and pitch</source>
        <translation>Swap roll and pitch</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>sensor mounted turned by 90 deg</source>
        <translation>sensor mounted turned by 90 deg</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Invert roll</source>
        <translation>Invert roll</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>sensor mounted facing aft</source>
        <translation>sensor mounted facing aft</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Invert pitch</source>
        <translation>Invert pitch</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Roll mounting offset</source>
        <translation>Roll mounting offset</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+9"/>
        <location filename="../../hardware/drivers/sim_sensor.cpp" line="+94"/>
        <location line="+29"/>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="+77"/>
        <location line="+18"/>
        <source>deg</source>
        <translation>deg</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>subtracted from roll</source>
        <translation>subtracted from roll</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Pitch mounting offset</source>
        <translation>Pitch mounting offset</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>subtracted from pitch</source>
        <translation>subtracted from pitch</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Require NMEA checksums</source>
        <translation>Require NMEA checksums</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>ASCII separator</source>
        <translation>ASCII separator</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>ASCII roll column</source>
        <translation>ASCII roll column</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>0-based</source>
        <translation>0-based</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ASCII pitch column</source>
        <translation>ASCII pitch column</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>-1: none</source>
        <translation>-1: none</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>ASCII scale to degrees</source>
        <translation>ASCII scale to degrees</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>XDR roll transducer</source>
        <translation>XDR roll transducer</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+9"/>
        <source>names separated by |</source>
        <translation>names separated by |</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>XDR pitch transducer</source>
        <translation>XDR pitch transducer</translation>
    </message>
    <message>
        <location filename="../../hardware/drivers/serial_sensor.cpp" line="-98"/>
        <location filename="../../hardware/drivers/serial_stand.cpp" line="-279"/>
        <source>Serial port</source>
        <translation>Serial port</translation>
    </message>
    <message>
        <location line="+3"/>
        <location filename="../../hardware/drivers/serial_stand.cpp" line="+3"/>
        <source>Baud rate</source>
        <translation>Baud rate</translation>
    </message>
    <message>
        <location line="+4"/>
        <location filename="../../hardware/drivers/serial_stand.cpp" line="+4"/>
        <source>bit/s</source>
        <translation>bit/s</translation>
    </message>
    <message>
        <location line="+5"/>
        <location filename="../../hardware/drivers/sim_sensor.cpp" line="-81"/>
        <source>Output rate</source>
        <translation>Output rate</translation>
    </message>
    <message>
        <location line="+4"/>
        <location filename="../../hardware/drivers/sim_sensor.cpp" line="+4"/>
        <location line="+28"/>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="-36"/>
        <location line="+63"/>
        <location line="+9"/>
        <source>Hz</source>
        <translation>Hz</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>the rate the sensor is set to (dejitter)</source>
        <translation>the rate the sensor is set to (dejitter)</translation>
    </message>
    <message>
        <location filename="../../hardware/drivers/serial_stand.cpp" line="+6"/>
        <source>Reply timeout</source>
        <translation>Reply timeout</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>ms</source>
        <translation>ms</translation>
    </message>
    <message>
        <location filename="../../hardware/drivers/sim_sensor.cpp" line="-45"/>
        <source>Preset</source>
        <translation>Preset</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the values below override it when set</source>
        <translation>the values below override it when set</translation>
    </message>
    <message>
        <location line="+2"/>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="-85"/>
        <source>Time compression</source>
        <translation>Time compression</translation>
    </message>
    <message>
        <location line="+4"/>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="+4"/>
        <source>x</source>
        <translation>x</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Gain</source>
        <translation>Gain</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Lag order</source>
        <translation>Lag order</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Bandwidth</source>
        <translation>Bandwidth</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Latency</source>
        <translation>Latency</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+58"/>
        <location line="+11"/>
        <location line="+11"/>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="+36"/>
        <location line="+54"/>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location line="-74"/>
        <source>White noise</source>
        <translation>White noise</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>sigma per sample</source>
        <translation>sigma per sample</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Bias drift</source>
        <translation>Bias drift</translation>
    </message>
    <message>
        <location line="+4"/>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="-36"/>
        <source>deg/s</source>
        <translation>deg/s</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Bias random walk</source>
        <translation>Bias random walk</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>deg/sqrt(s)</source>
        <translation>deg/sqrt(s)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Resolution</source>
        <translation>Resolution</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Noise seed</source>
        <translation>Noise seed</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>HRM interval</source>
        <translation>HRM interval</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>an HRM sentence (heel, roll period, roll amplitudes) this often; 0: none</source>
        <translation>an HRM sentence (heel, roll period, roll amplitudes) this often; 0: none</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Freeze the output at</source>
        <translation>Freeze the output at</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>seconds after the sensor opens; &lt; 0: never</source>
        <translation>seconds after the sensor opens; &lt; 0: never</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Reverse the output&apos;s sign at</source>
        <translation>Reverse the output&apos;s sign at</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>seconds after the sensor opens; &lt; 0: never (a sensor mounted the wrong way round)</source>
        <translation>seconds after the sensor opens; &lt; 0: never (a sensor mounted the wrong way round)</translation>
    </message>
    <message>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="-51"/>
        <source>device seconds per host second</source>
        <translation>device seconds per host second</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Servo bandwidth</source>
        <translation>Servo bandwidth</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Servo damping</source>
        <translation>Servo damping</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Encoder step</source>
        <translation>Encoder step</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Controlled stop ramp</source>
        <translation>Controlled stop ramp</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Angle limit</source>
        <translation>Angle limit</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Rate limit</source>
        <translation>Rate limit</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Acceleration limit</source>
        <translation>Acceleration limit</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>deg/s^2</source>
        <translation>deg/s^2</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Lowest frequency</source>
        <translation>Lowest frequency</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Highest frequency</source>
        <translation>Highest frequency</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Inject a drive fault at</source>
        <translation>Inject a drive fault at</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>run time; &lt; 0: never</source>
        <translation>run time; &lt; 0: never</translation>
    </message>
</context>
<context>
    <name>rb::hw::SimSensor</name>
    <message>
        <location filename="../../hardware/drivers/sim_sensor.cpp" line="+32"/>
        <source>ideal sensor</source>
        <translation>ideal sensor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>inclinometer</source>
        <translation>inclinometer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>paper-inclinometer</source>
        <translation>paper-inclinometer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>inclinometer, HRM roll period 3 % long</source>
        <translation>inclinometer, HRM roll period 3 % long</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>inclinometer, HRM roll amplitudes 15 % large</source>
        <translation>inclinometer, HRM roll amplitudes 15 % large</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MEMS gyro vertical</source>
        <translation>MEMS gyro vertical</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>motion reference unit</source>
        <translation>motion reference unit</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>simulated %1 (%2, %3 Hz)</source>
        <translation>simulated %1 (%2, %3 Hz)</translation>
    </message>
</context>
<context>
    <name>rb::hw::SimStand</name>
    <message>
        <location filename="../../hardware/drivers/sim_stand.cpp" line="+7"/>
        <source>simulated stand (speed %1)</source>
        <translation>simulated stand (speed %1)</translation>
    </message>
    <message>
        <location line="+43"/>
        <source>program refused: %1</source>
        <translation>program refused: %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>program uploaded</source>
        <translation>program uploaded</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>RUN: not connected</source>
        <translation>RUN: not connected</translation>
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
        <translation>stopped by %1</translation>
    </message>
</context>
<context>
    <name>rb::hw::TestLifecycle</name>
    <message>
        <location filename="../../hardware/recorder/test_lifecycle.cpp" line="+39"/>
        <source>another run is live: %1</source>
        <translation>another run is live: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the test&apos;s session is not open</source>
        <translation>the test&apos;s session is not open</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the test&apos;s session file has failed</source>
        <translation>the test&apos;s session file has failed</translation>
    </message>
</context>
<context>
    <name>rb::report</name>
    <message>
        <location filename="../../core/report/evidence_check.cpp" line="+39"/>
        <source>the session&apos;s data differs from the data this protocol was computed from</source>
        <translation>the session&apos;s data differs from the data this protocol was computed from</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>the session&apos;s data differs from the data this protocol was computed from: it is another session (%1; the protocol names %2)</source>
        <translation>the session&apos;s data differs from the data this protocol was computed from: it is another session (%1; the protocol names %2)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>the session&apos;s data differs from the data this protocol was computed from (content digest %1, the protocol states %2)</source>
        <translation>the session&apos;s data differs from the data this protocol was computed from (content digest %1, the protocol states %2)</translation>
    </message>
    <message>
        <location filename="../../core/report/sign_verify.cpp" line="+88"/>
        <source>self-signed test certificate: identity not established</source>
        <translation>self-signed test certificate: identity not established</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>trusted by the lab&apos;s NSS database</source>
        <translation>trusted by the lab&apos;s NSS database</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not trusted by the lab&apos;s NSS database (%1)</source>
        <translation>not trusted by the lab&apos;s NSS database (%1)</translation>
    </message>
    <message>
        <location filename="../../core/report/session_signature.cpp" line="+88"/>
        <source>the data differs from the data that was signed (content digest now %1, signed %2)</source>
        <translation>the data differs from the data that was signed (content digest now %1, signed %2)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>no NSS database at %1 to check the signature against</source>
        <translation>no NSS database at %1 to check the signature against</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the signer&apos;s certificate is not trusted by the NSS database %1</source>
        <translation>the signer&apos;s certificate is not trusted by the NSS database %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>the CMS signature does not hold (NSS: %1)</source>
        <translation>the CMS signature does not hold (NSS: %1)</translation>
    </message>
</context>
<context>
    <name>rb::report::ProtocolTextSource</name>
    <message>
        <location filename="../../core/report/protocol_texts.cpp" line="+38"/>
        <source>Test report: dynamic error of a navigation sensor under ship roll motion</source>
        <translation>Test report: dynamic error of a navigation sensor under ship roll motion</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Protocol</source>
        <translation>Protocol</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Page %1 of %2</source>
        <translation>Page %1 of %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>End of report</source>
        <translation>End of report</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Amended protocol: it replaces protocol %1. Reason: %2</source>
        <translation>Amended protocol: it replaces protocol %1. Reason: %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>ISO/IEC 17025:2017 7.8.2.1</source>
        <translation>ISO/IEC 17025:2017 7.8.2.1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1. Laboratory</source>
        <translation>1. Laboratory</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>2. Customer</source>
        <translation>2. Customer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>3. Item tested</source>
        <translation>3. Item tested</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>4. Dates and sampling</source>
        <translation>4. Dates and sampling</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>5. Method and conditions</source>
        <translation>5. Method and conditions</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>6. Results</source>
        <translation>6. Results</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>7. Deviations from the method</source>
        <translation>7. Deviations from the method</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>8. Decision rule and statement of conformity</source>
        <translation>8. Decision rule and statement of conformity</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>9. Authorisation</source>
        <translation>9. Authorisation</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Name</source>
        <translation>Name</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Address</source>
        <translation>Address</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Contact</source>
        <translation>Contact</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Location of the work</source>
        <translation>Location of the work</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not stated</source>
        <translation>not stated</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Type</source>
        <translation>Type</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Model</source>
        <translation>Model</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Manufacturer</source>
        <translation>Manufacturer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Serial number</source>
        <translation>Serial number</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Firmware</source>
        <translation>Firmware</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Description</source>
        <translation>Description</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Condition on receipt</source>
        <translation>Condition on receipt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Date received</source>
        <translation>Date received</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Date(s) tested</source>
        <translation>Date(s) tested</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Date of issue</source>
        <translation>Date of issue</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sampling</source>
        <translation>Sampling</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Not applicable: the item was submitted by the customer; the laboratory did no sampling.</source>
        <translation>Not applicable: the item was submitted by the customer; the laboratory did no sampling.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Method</source>
        <translation>Method</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dynamic error by the correlation and spectral method of D. G. Gryazin and O. O. Belova, &quot;Experimental method for estimating the dynamic error of devices and sensors under their operating conditions&quot;, Sci. Tech. J. Inf. Technol. Mech. Opt. 23(3), 2023, 652–658, doi:10.17586/2226-1494-2023-23-3-652-658.</source>
        <translation>Dynamic error by the correlation and spectral method of D. G. Gryazin and O. O. Belova, &quot;Experimental method for estimating the dynamic error of devices and sensors under their operating conditions&quot;, Sci. Tech. J. Inf. Technol. Mech. Opt. 23(3), 2023, 652–658, doi:10.17586/2226-1494-2023-23-3-652-658.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Software</source>
        <translation>Software</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Analysis parameters</source>
        <translation>Analysis parameters</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Motion stand</source>
        <translation>Motion stand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stand calibration</source>
        <translation>Stand calibration</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reference angle standard uncertainty</source>
        <translation>Reference angle standard uncertainty</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Environment</source>
        <translation>Environment</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Test profile</source>
        <translation>Test profile</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Operator</source>
        <translation>Operator</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dynamic error (stage 2)</source>
        <translation>Dynamic error (stage 2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dynamic error RMS σ</source>
        <translation>Dynamic error RMS σ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>95 % confidence interval of σ</source>
        <translation>95 % confidence interval of σ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Equivalent degrees of freedom</source>
        <translation>Equivalent degrees of freedom</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bias (static error, removed)</source>
        <translation>Bias (static error, removed)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>expanded uncertainty U (k = 2)</source>
        <translation>expanded uncertainty U (k = 2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Offset at rest</source>
        <translation>Offset at rest</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 over %2 s of rest; U (k = 2) = %3</source>
        <translation>%1 over %2 s of rest; U (k = 2) = %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dynamic bias b (in motion minus at rest)</source>
        <translation>Dynamic bias b (in motion minus at rest)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Total error √(b² + σ²)</source>
        <translation>Total error √(b² + σ²)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS in the working band</source>
        <translation>RMS in the working band</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Record</source>
        <translation>Record</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Correlation interval M, lag window</source>
        <translation>Correlation interval M, lag window</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Apparent latency</source>
        <translation>Apparent latency</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Share of the variance explained by the motion</source>
        <translation>Share of the variance explained by the motion</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Cross-checks (sample RMS, Welch RMS)</source>
        <translation>Cross-checks (sample RMS, Welch RMS)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Low-frequency drift share</source>
        <translation>Low-frequency drift share</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>High-frequency noise share</source>
        <translation>High-frequency noise share</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Flags</source>
        <translation>Flags</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Error peaks</source>
        <translation>Error peaks</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Linearity (stage 1): gain K(T, A)</source>
        <translation>Linearity (stage 1): gain K(T, A)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>T, s|A, deg|K|U(K)|phase, deg|U(φ), deg|resid., deg|THD|pass|decision</source>
        <translation>T, s|A, deg|K|U(K)|phase, deg|U(φ), deg|resid., deg|THD|pass|decision</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>U(K), U(φ): expanded uncertainties U = k u with k = 2 (about 95 %; JCGM 100:2008), from the least-squares covariance of the sine fits of reference and device and the residuals&apos; spectra at the period; — where the stored point carries none. A point passes when |K − 1| does not exceed the tolerance; its decision by guarded acceptance (guard band w = U) is yes when |K − 1| + U does not exceed it, no when |K − 1| − U does, otherwise undecided (no statement possible).</source>
        <translation>U(K), U(φ): expanded uncertainties U = k u with k = 2 (about 95 %; JCGM 100:2008), from the least-squares covariance of the sine fits of reference and device and the residuals&apos; spectra at the period; — where the stored point carries none. A point passes when |K − 1| does not exceed the tolerance; its decision by guarded acceptance (guard band w = U) is yes when |K − 1| + U does not exceed it, no when |K − 1| − U does, otherwise undecided (no statement possible).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>undecided</source>
        <translation>undecided</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Mean K = %1 ± %2 (tolerance ±%3): %4</source>
        <translation>Mean K = %1 ± %2 (tolerance ±%3): %4</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>yes</source>
        <translation>yes</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no</source>
        <translation>no</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Diagnostics</source>
        <translation>Diagnostics</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor noise at rest</source>
        <translation>Sensor noise at rest</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 samples at %2 Hz (%3 s), the stand held still at 0°</source>
        <translation>%1 samples at %2 Hz (%3 s), the stand held still at 0°</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>White angle noise N</source>
        <translation>White angle noise N</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bias instability B</source>
        <translation>Bias instability B</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (lowest deviation at τ = %2 s)</source>
        <translation>%1 (lowest deviation at τ = %2 s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Random walk K</source>
        <translation>Random walk K</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lowest Allan deviation</source>
        <translation>Lowest Allan deviation</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1° at τ = %2 s</source>
        <translation>%1° at τ = %2 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor drift in the budget of σ</source>
        <translation>Sensor drift in the budget of σ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>u = %1° (the Allan deviation at τ = T/2 = %2 s)</source>
        <translation>u = %1° (the Allan deviation at τ = T/2 = %2 s)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not supported by the data</source>
        <translation>not supported by the data</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Overlapping Allan deviation of the angle at rest</source>
        <translation>Overlapping Allan deviation of the angle at rest</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>τ, s</source>
        <translation>τ, s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ(τ), deg</source>
        <translation>σ(τ), deg</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ(τ)</source>
        <translation>σ(τ)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The angle recorded at rest is treated as frequency-like data; its overlapping Allan deviation over octave τ (NIST SP 1065, Riley 2008) is fitted with the model σ²(τ) = N²/τ + (2 ln 2/π) B² + K² τ/3 (IEEE Std 952-1997 annex C; IEEE Std 1554-2005). The analysis of σ removes the mean error of its record, so the sensor&apos;s wander within a record of length T enters the budget of σ as the Allan deviation at τ = T/2.</source>
        <translation>The angle recorded at rest is treated as frequency-like data; its overlapping Allan deviation over octave τ (NIST SP 1065, Riley 2008) is fitted with the model σ²(τ) = N²/τ + (2 ln 2/π) B² + K² τ/3 (IEEE Std 952-1997 annex C; IEEE Std 1554-2005). The analysis of σ removes the mean error of its record, so the sensor&apos;s wander within a record of length T enters the budget of σ as the Allan deviation at τ = T/2.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The results relate only to the item tested.</source>
        <translation>The results relate only to the item tested.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No results in this protocol come from external providers.</source>
        <translation>No results in this protocol come from external providers.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The records analysed were supplied as files and not recorded on this laboratory&apos;s stand: %1.</source>
        <translation>The records analysed were supplied as files and not recorded on this laboratory&apos;s stand: %1.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Decision rule (ISO/IEC 17025:2017 7.8.6; ILAC-G8:09/2019, guarded acceptance with guard band w = U): the item conforms when σ + U does not exceed the specified tolerance T, U being the expanded uncertainty of σ (JCGM 100:2008) with coverage factor k for about 95 %; it does not conform when σ − U exceeds T; otherwise no statement of conformity is possible.</source>
        <translation>Decision rule (ISO/IEC 17025:2017 7.8.6; ILAC-G8:09/2019, guarded acceptance with guard band w = U): the item conforms when σ + U does not exceed the specified tolerance T, U being the expanded uncertainty of σ (JCGM 100:2008) with coverage factor k for about 95 %; it does not conform when σ − U exceeds T; otherwise no statement of conformity is possible.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>CONFORMS: σ = %1° with U = %2° (k = %3); σ + U does not exceed T = %4°.</source>
        <translation>CONFORMS: σ = %1° with U = %2° (k = %3); σ + U does not exceed T = %4°.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>DOES NOT CONFORM: σ = %1° exceeds T = %4° by more than U = %2° (k = %3).</source>
        <translation>DOES NOT CONFORM: σ = %1° exceeds T = %4° by more than U = %2° (k = %3).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>NO STATEMENT OF CONFORMITY: T = %4° lies within σ ± U = %1° ± %2° (k = %3).</source>
        <translation>NO STATEMENT OF CONFORMITY: T = %4° lies within σ ± U = %1° ± %2° (k = %3).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Expanded uncertainty of σ (JCGM 100:2008)</source>
        <translation>Expanded uncertainty of σ (JCGM 100:2008)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>U = %1, k = %2 (ν_eff = %3), u_c = %4</source>
        <translation>U = %1, k = %2 (ν_eff = %3), u_c = %4</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The dynamic run did not complete: no statement of conformity is made.</source>
        <translation>The dynamic run did not complete: no statement of conformity is made.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No tolerance is specified for the item: no statement of conformity is made.</source>
        <translation>No tolerance is specified for the item: no statement of conformity is made.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>DOES NOT CONFORM: the linearity stage failed, so the channel is not linear.</source>
        <translation>DOES NOT CONFORM: the linearity stage failed, so the channel is not linear.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No linearity stage (stage 1 of the method) is recorded in the session.</source>
        <translation>No linearity stage (stage 1 of the method) is recorded in the session.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The dynamic run ended as %1: %2.</source>
        <translation>The dynamic run ended as %1: %2.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No stand program with harmonics is recorded: the target spectrum cannot be shown.</source>
        <translation>No stand program with harmonics is recorded: the target spectrum cannot be shown.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The results are from analysis revision %1 (%2); the original revision is kept in the session.</source>
        <translation>The results are from analysis revision %1 (%2); the original revision is kept in the session.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The session file reports integrity issues: %1.</source>
        <translation>The session file reports integrity issues: %1.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>No dynamic-error result is recorded in the session.</source>
        <translation>No dynamic-error result is recorded in the session.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>None.</source>
        <translation>None.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Authorised by</source>
        <translation>Authorised by</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>This protocol is signed electronically (embedded PDF signature, CMS, SHA-256) with the certificate: %1.</source>
        <translation>This protocol is signed electronically (embedded PDF signature, CMS, SHA-256) with the certificate: %1.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>WARNING: signed with a SELF-SIGNED TEST CERTIFICATE that no certification authority issued to the laboratory. The signature shows that the document is unchanged, not who issued it.</source>
        <translation>WARNING: signed with a SELF-SIGNED TEST CERTIFICATE that no certification authority issued to the laboratory. The signature shows that the document is unchanged, not who issued it.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>This protocol is not signed electronically.</source>
        <translation>This protocol is not signed electronically.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Error power spectral density G(f)</source>
        <translation>Error power spectral density G(f)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frequency, Hz</source>
        <translation>Frequency, Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>G, deg²/Hz</source>
        <translation>G, deg²/Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Amplitude spectra: target (program) and reproduced (stand)</source>
        <translation>Amplitude spectra: target (program) and reproduced (stand)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Amplitude, deg</source>
        <translation>Amplitude, deg</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>target</source>
        <translation>target</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>reproduced</source>
        <translation>reproduced</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>working band</source>
        <translation>working band</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Frequency response H(f) = G_xy / G_xx of the sensor: gain where coherent, and coherence</source>
        <translation>Frequency response H(f) = G_xy / G_xx of the sensor: gain where coherent, and coherence</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>|H|, γ²</source>
        <translation>|H|, γ²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>gain |H|</source>
        <translation>gain |H|</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>coherence γ²</source>
        <translation>coherence γ²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Phase of H(f) where coherent (a lag shows as a falling line)</source>
        <translation>Phase of H(f) where coherent (a lag shows as a falling line)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Phase, deg</source>
        <translation>Phase, deg</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>phase of H</source>
        <translation>phase of H</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>10. Technical records</source>
        <translation>10. Technical records</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The results were computed from the session below. The SHA-256 content digest covers every sample, the runs and their programs, the metadata and the analyses up to the one named (docs/session-format.md).</source>
        <translation>The results were computed from the session below. The SHA-256 content digest covers every sample, the runs and their programs, the metadata and the analyses up to the one named (docs/session-format.md).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Session id</source>
        <translation>Session id</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session file</source>
        <translation>Session file</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Content digest (SHA-256)</source>
        <translation>Content digest (SHA-256)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Covers analyses</source>
        <translation>Covers analyses</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Analyses reported</source>
        <translation>Analyses reported</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>dynamic</source>
        <translation>dynamic</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>linearity</source>
        <translation>linearity</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Check: rollbench-cli verify PROTOCOL.pdf --session FILE.rbsession</source>
        <translation>Check: rollbench-cli verify PROTOCOL.pdf --session FILE.rbsession</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: run %2, revision %3 (analysis %4)</source>
        <translation>%1: run %2, revision %3 (analysis %4)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 samples, %2 Hz, %3 s</source>
        <translation>%1 samples, %2 Hz, %3 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 (%2–%3 Hz)</source>
        <translation>%1 (%2–%3 Hz)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 s (%2), %3</source>
        <translation>%1 s (%2), %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 s</source>
        <translation>%1 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 Hz (%2 %)</source>
        <translation>%1 Hz (%2 %)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>low-frequency drift</source>
        <translation>low-frequency drift</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>high-frequency noise</source>
        <translation>high-frequency noise</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>6.%1 IMO MSC.363(92) criterion: %2</source>
        <translation>6.%1 IMO MSC.363(92) criterion: %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Type test of an electronic inclinometer to IMO resolution MSC.363(92) by the methods of ISO/PAS 19697 (profile imo-msc363): the instrument&apos;s HRM sentence (IEC 61162-1) is compared at each report with the reference computed by the same definitions from the stand&apos;s encoder over the same window, lined up in time (the instrument&apos;s delay: %1 s).</source>
        <translation>Type test of an electronic inclinometer to IMO resolution MSC.363(92) by the methods of ISO/PAS 19697 (profile imo-msc363): the instrument&apos;s HRM sentence (IEC 61162-1) is compared at each report with the reference computed by the same definitions from the stand&apos;s encoder over the same window, lined up in time (the instrument&apos;s delay: %1 s).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The profile&apos;s parameters (heel steps, roll periods and amplitudes, durations, windows, limits) were set by the laboratory from its copy of the standard and are stored with the session; RollBench&apos;s defaults are documented in docs/imo-profile.md.</source>
        <translation>The profile&apos;s parameters (heel steps, roll periods and amplitudes, durations, windows, limits) were set by the laboratory from its copy of the standard and are stored with the session; RollBench&apos;s defaults are documented in docs/imo-profile.md.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Profile parameters</source>
        <translation>Profile parameters</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>heel angle</source>
        <translation>heel angle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll period</source>
        <translation>roll period</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll amplitude to port</source>
        <translation>roll amplitude to port</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll amplitude to starboard</source>
        <translation>roll amplitude to starboard</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>MSC.363(92), annex, section 3 (definitions): the actual heel angle is the momentary angle of roll referenced to a levelled ship; read at the static heel steps after settling. The heel under roll is the paper&apos;s dynamic error below.</source>
        <translation>MSC.363(92), annex, section 3 (definitions): the actual heel angle is the momentary angle of roll referenced to a levelled ship; read at the static heel steps after settling. The heel under roll is the paper&apos;s dynamic error below.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>MSC.363(92), annex, section 3 (definitions): the roll period is the time between two successive maximum values of heel angle on the same side of the ship; read during the regular and the irregular roll.</source>
        <translation>MSC.363(92), annex, section 3 (definitions): the roll period is the time between two successive maximum values of heel angle on the same side of the ship; read during the regular and the irregular roll.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>MSC.363(92), annex, section 3 (definitions): the roll amplitude is the maximum value of heel angle to port or starboard side; read during the regular and the irregular roll.</source>
        <translation>MSC.363(92), annex, section 3 (definitions): the roll amplitude is the maximum value of heel angle to port or starboard side; read during the regular and the irregular roll.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Limit (MSC.363(92), minimum accuracy; tested by ISO/PAS 19697): 5 % of reading or 1 deg, whichever is greater, at each reading.</source>
        <translation>Limit (MSC.363(92), minimum accuracy; tested by ISO/PAS 19697): 5 % of reading or 1 deg, whichever is greater, at each reading.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Limit (MSC.363(92), minimum accuracy; tested by ISO/PAS 19697): 5 % of reading or 1 s, whichever is greater, at each reading.</source>
        <translation>Limit (MSC.363(92), minimum accuracy; tested by ISO/PAS 19697): 5 % of reading or 1 s, whichever is greater, at each reading.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Expanded uncertainty U (GUM, k = 2) of each error: the stand&apos;s calibration, the encoder&apos;s and the sentence&apos;s resolution.</source>
        <translation>Expanded uncertainty U (GUM, k = 2) of each error: the stand&apos;s calibration, the encoder&apos;s and the sentence&apos;s resolution.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Expanded uncertainty U (GUM, k = 2) of each error: the timing of the two reference maxima from the encoder&apos;s resolution at the peak&apos;s curvature, and the sentence&apos;s resolution.</source>
        <translation>Expanded uncertainty U (GUM, k = 2) of each error: the timing of the two reference maxima from the encoder&apos;s resolution at the peak&apos;s curvature, and the sentence&apos;s resolution.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Readings (reports not used: the reference is not fixed within %1 s, by the hysteresis or the smoothing, the window precedes the run, or the roll is under %2 deg)</source>
        <translation>Readings (reports not used: the reference is not fixed within %1 s, by the hysteresis or the smoothing, the window precedes the run, or the roll is under %2 deg)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Largest error</source>
        <translation>Largest error</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS error</source>
        <translation>RMS error</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reading nearest its limit</source>
        <translation>Reading nearest its limit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>reading %1, error %2, limit %3, U %4</source>
        <translation>reading %1, error %2, limit %3, U %4</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Decision (every reading)</source>
        <translation>Decision (every reading)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Dynamic error sigma of the heel (paper&apos;s method, irregular roll)</source>
        <translation>Dynamic error sigma of the heel (paper&apos;s method, irregular roll)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 deg, U = %2 deg (k from the budget, 95 %)</source>
        <translation>%1 deg, U = %2 deg (k from the budget, 95 %)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not analysed</source>
        <translation>not analysed</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The IMO MSC.363(92) criteria could not be evaluated: %1</source>
        <translation>The IMO MSC.363(92) criteria could not be evaluated: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Decision rule (ILAC-G8:09/2019, %1): a reading passes when |error| + U &lt;= limit and fails when |error| - U &gt; limit; the criterion passes when every reading passes and fails when one fails.</source>
        <translation>Decision rule (ILAC-G8:09/2019, %1): a reading passes when |error| + U &lt;= limit and fails when |error| - U &gt; limit; the criterion passes when every reading passes and fails when one fails.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>guarded acceptance, guard band w = U</source>
        <translation>guarded acceptance, guard band w = U</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>simple acceptance, w = 0</source>
        <translation>simple acceptance, w = 0</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Decision rule (ISO/IEC 17025:2017 7.8.6; ILAC-G8:09/2019, %1): each reading of each criterion of the profile (sections 6.1-6.4) conforms when |error| + U does not exceed its limit and does not conform when |error| - U exceeds it, U being the reading&apos;s expanded uncertainty (JCGM 100:2008, k = 2); otherwise no statement is possible for it. The item conforms when every reading of every criterion conforms, does not conform when one does not, and otherwise no statement of conformity is possible. Where a tolerance T of the dynamic error sigma is specified, sigma + U must not exceed T as well.</source>
        <translation>Decision rule (ISO/IEC 17025:2017 7.8.6; ILAC-G8:09/2019, %1): each reading of each criterion of the profile (sections 6.1-6.4) conforms when |error| + U does not exceed its limit and does not conform when |error| - U exceeds it, U being the reading&apos;s expanded uncertainty (JCGM 100:2008, k = 2); otherwise no statement is possible for it. The item conforms when every reading of every criterion conforms, does not conform when one does not, and otherwise no statement of conformity is possible. Where a tolerance T of the dynamic error sigma is specified, sigma + U must not exceed T as well.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>CONFORMS to %1: every reading of the four criteria conforms.</source>
        <translation>CONFORMS to %1: every reading of the four criteria conforms.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>DOES NOT CONFORM to %1: %2 (a reading&apos;s error exceeds its limit by more than U).</source>
        <translation>DOES NOT CONFORM to %1: %2 (a reading&apos;s error exceeds its limit by more than U).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>NO STATEMENT OF CONFORMITY to %1: %2 (a reading lies within U of its limit).</source>
        <translation>NO STATEMENT OF CONFORMITY to %1: %2 (a reading lies within U of its limit).</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>8.1 Opinions and interpretations</source>
        <translation>8.1 Opinions and interpretations</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>OPINION AND INTERPRETATION (ISO/IEC 17025:2017 7.8.7), not a result of the measurement: the error the item would show in service, predicted from this test, and how far the stand&apos;s result carries to the field.</source>
        <translation>OPINION AND INTERPRETATION (ISO/IEC 17025:2017 7.8.7), not a result of the measurement: the error the item would show in service, predicted from this test, and how far the stand&apos;s result carries to the field.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Basis: the frequency response H(f) and the noise of the item estimated from the dynamic run %1 (the equalised multisine), applied to the roll the stand reproduced from a field record in run %2 (the field replay), which was also measured.</source>
        <translation>Basis: the frequency response H(f) and the noise of the item estimated from the dynamic run %1 (the equalised multisine), applied to the roll the stand reproduced from a field record in run %2 (the field replay), which was also measured.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Predicted dynamic error σ in service</source>
        <translation>Predicted dynamic error σ in service</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, U = %2 (k = %3)</source>
        <translation>%1, U = %2 (k = %3)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Of it: from the motion, from the noise</source>
        <translation>Of it: from the motion, from the noise</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, %2</source>
        <translation>%1, %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The roll it is predicted for</source>
        <translation>The roll it is predicted for</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS %1, peak period %2 s</source>
        <translation>RMS %1, peak period %2 s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Share of that roll&apos;s variance outside the band the stand run covered (not in the prediction)</source>
        <translation>Share of that roll&apos;s variance outside the band the stand run covered (not in the prediction)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Measured σ, equalised multisine</source>
        <translation>Measured σ, equalised multisine</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Measured σ, field replay</source>
        <translation>Measured σ, field replay</translation>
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
        <translation>multisine–replay %1, prediction–replay %2, prediction–multisine %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Method: σ_pred² = ∫ |H(f) − 1|² S_roll(f) df + ∫ G_noise(f) df over the covered band (Bendat &amp; Piersol, Random Data, 4th ed., 2010); U from the random error of H, the noise estimate and the sampling of the roll spectrum (JCGM 100:2008). E_n ≤ 1 means the two agree within their uncertainties. The prediction assumes the item linear and mounted as on the stand; a different lever arm on the ship changes it (docs/method.md).</source>
        <translation>Method: σ_pred² = ∫ |H(f) − 1|² S_roll(f) df + ∫ G_noise(f) df over the covered band (Bendat &amp; Piersol, Random Data, 4th ed., 2010); U from the random error of H, the noise estimate and the sampling of the roll spectrum (JCGM 100:2008). E_n ≤ 1 means the two agree within their uncertainties. The prediction assumes the item linear and mounted as on the stand; a different lever arm on the ship changes it (docs/method.md).</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Lever arm (the item&apos;s height above the roll axis)</source>
        <translation>Lever arm (the item&apos;s height above the roll axis)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>on the stand %1, on the ship %2</source>
        <translation>on the stand %1, on the ship %2</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>not given</source>
        <translation>not given</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Basis: the frequency response H(f) and the noise of the item estimated from the dynamic run %1, applied to the operating condition below.</source>
        <translation>Basis: the frequency response H(f) and the noise of the item estimated from the dynamic run %1, applied to the operating condition below.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Operating condition</source>
        <translation>Operating condition</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Measured σ on the stand</source>
        <translation>Measured σ on the stand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ of the sea trial (as entered)</source>
        <translation>σ of the sea trial (as entered)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1, U not given (0 in E_n)</source>
        <translation>%1, U not given (0 in E_n)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stand–prediction %1, prediction–sea trial %2, stand–sea trial %3</source>
        <translation>stand–prediction %1, prediction–sea trial %2, stand–sea trial %3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>H moved from the stand&apos;s lever arm to the ship&apos;s before the prediction.</source>
        <translation>H moved from the stand&apos;s lever arm to the ship&apos;s before the prediction.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>H not moved between lever arms (both are needed): the prediction assumes the item mounted on the ship as on the stand.</source>
        <translation>H not moved between lever arms (both are needed): the prediction assumes the item mounted on the ship as on the stand.</translation>
    </message>
    <message>
        <location line="-66"/>
        <source>pass</source>
        <translation>pass</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>fail</source>
        <translation>fail</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no statement</source>
        <translation>no statement</translation>
    </message>
</context>
<context>
    <name>rb::session::Integrity</name>
    <message>
        <location filename="../../core/session/integrity.cpp" line="+23"/>
        <source>the header&apos;s page size %1 is invalid</source>
        <translation>the header&apos;s page size %1 is invalid</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>truncated or extended: %1 bytes is not a whole number of %2-byte pages</source>
        <translation>truncated or extended: %1 bytes is not a whole number of %2-byte pages</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>truncated: the header says %1 pages (%2 bytes), the file has %3 bytes</source>
        <translation>truncated: the header says %1 pages (%2 bytes), the file has %3 bytes</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>chunk %1 (stream %2, seq %3)</source>
        <translation>chunk %1 (stream %2, seq %3)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>sequence jumps from %1 to %2: chunks are missing</source>
        <translation>sequence jumps from %1 to %2: chunks are missing</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>analysis %1</source>
        <translation>analysis %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the stored result does not match its SHA-256</source>
        <translation>the stored result does not match its SHA-256</translation>
    </message>
    <message>
        <location line="-26"/>
        <source>audit entry %1</source>
        <translation>audit entry %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>the samples, runs, analyses or metadata differ from those recorded when the session was closed (%1 chunks then, %2 now)</source>
        <translation>the samples, runs, analyses or metadata differ from those recorded when the session was closed (%1 chunks then, %2 now)</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>closed, but no session.close entry</source>
        <translation>closed, but no session.close entry</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>%1: recording in progress: nothing committed yet</source>
        <translation>%1: recording in progress: nothing committed yet</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>has a write-ahead log: the file was not closed; its last commits are read from the log</source>
        <translation>has a write-ahead log: the file was not closed; its last commits are read from the log</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>whole-file CRC-32 is %1 but the seal says %2: the file was changed or damaged after it was closed</source>
        <translation>whole-file CRC-32 is %1 but the seal says %2: the file was changed or damaged after it was closed</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>unreadable</source>
        <translation>unreadable</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>recording in progress: this is a snapshot of what the writer has committed so far</source>
        <translation>recording in progress: this is a snapshot of what the writer has committed so far</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>a review is in progress: the session is open for append</source>
        <translation>a review is in progress: the session is open for append</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>recording was interrupted (kill, crash or power loss): runs left running read as interrupted</source>
        <translation>recording was interrupted (kill, crash or power loss): runs left running read as interrupted</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>a review was interrupted before it was closed</source>
        <translation>a review was interrupted before it was closed</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>unknown state &apos;%1&apos;</source>
        <translation>unknown state &apos;%1&apos;</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>closed, but its whole-file seal is missing</source>
        <translation>closed, but its whole-file seal is missing</translation>
    </message>
</context>
<context>
    <name>rb::session::LiveLock</name>
    <message>
        <location filename="../../core/session/live_lock.cpp" line="+41"/>
        <source>%1: recording in progress (a writer holds the session open); re-analyse it after the recording has closed</source>
        <translation>%1: recording in progress (a writer holds the session open); re-analyse it after the recording has closed</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: recording in progress (a writer holds the session open); issue a protocol of it after the recording has closed</source>
        <translation>%1: recording in progress (a writer holds the session open); issue a protocol of it after the recording has closed</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1: recording in progress (a writer holds the session open); change it after the recording has closed</source>
        <translation>%1: recording in progress (a writer holds the session open); change it after the recording has closed</translation>
    </message>
</context>
<context>
    <name>rb::ui::AllanPlot</name>
    <message>
        <location filename="../../ui/plots/allan_plot.cpp" line="+28"/>
        <source>τ, s</source>
        <translation>τ, s</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Allan deviation σ(τ), °</source>
        <translation>Allan deviation σ(τ), °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ(τ), 68 % interval</source>
        <translation>σ(τ), 68 % interval</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>white angle noise (slope −½)</source>
        <translation>white angle noise (slope −½)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>bias instability (slope 0)</source>
        <translation>bias instability (slope 0)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>random walk (slope +½)</source>
        <translation>random walk (slope +½)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>fitted model</source>
        <translation>fitted model</translation>
    </message>
    <message>
        <location line="+92"/>
        <source>−½: N = %1 °·s^½</source>
        <translation>−½: N = %1 °·s^½</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>0: B = %1 ° at τ = %2 s</source>
        <translation>0: B = %1 ° at τ = %2 s</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>+½: K = %1 °/s^½</source>
        <translation>+½: K = %1 °/s^½</translation>
    </message>
</context>
<context>
    <name>rb::ui::ArchivePanel</name>
    <message>
        <location filename="../../ui/browser/archive_panel.cpp" line="+25"/>
        <source>serial</source>
        <translation>serial</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>model</source>
        <translation>model</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>since YYYY-MM-DD</source>
        <translation>since YYYY-MM-DD</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>any verdict</source>
        <translation>any verdict</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>pass</source>
        <translation>pass</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>fail</source>
        <translation>fail</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>no verdict</source>
        <translation>no verdict</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Refresh</source>
        <translation>&amp;Refresh</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Trend of the model</source>
        <translation>&amp;Trend of the model</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Connection…</source>
        <translation>Connection…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Push queued now</source>
        <translation>Push queued now</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Trend of %1</source>
        <translation>Trend of %1</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Trend</source>
        <translation>Trend</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Type the model whose trend to show.</source>
        <translation>Type the model whose trend to show.</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Queue: empty</source>
        <translation>Queue: empty</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Queue: %1 waiting</source>
        <translation>Queue: %1 waiting</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Pushes wait here while the archive is unreachable</source>
        <translation>Pushes wait here while the archive is unreachable</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+25"/>
        <source>Archive connection</source>
        <translation>Archive connection</translation>
    </message>
    <message>
        <location line="-20"/>
        <source>Push each finished test automatically</source>
        <translation>Push each finished test automatically</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>No password here: libpq reads it from ~/.pgpass, PGPASSFILE or a service file.</source>
        <translation>No password here: libpq reads it from ~/.pgpass, PGPASSFILE or a service file.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Server (libpq URL)</source>
        <translation>Server (libpq URL)</translation>
    </message>
</context>
<context>
    <name>rb::ui::ArchiveSource</name>
    <message>
        <location filename="../../ui/browser/archive_source.cpp" line="+29"/>
        <location line="+28"/>
        <source>Archive</source>
        <translation>Archive</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Archive trend</source>
        <translation>Archive trend</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Archive queue</source>
        <translation>Archive queue</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>no archive connection is set (Archive settings)</source>
        <translation>no archive connection is set (Archive settings)</translation>
    </message>
</context>
<context>
    <name>rb::ui::ArchiveTableModel</name>
    <message>
        <location filename="../../ui/browser/archive_table_model.cpp" line="+42"/>
        <source>%1, content %2</source>
        <translation>%1, content %2</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Id</source>
        <translation>Id</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Device</source>
        <translation>Device</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Serial</source>
        <translation>Serial</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Archived test</source>
        <translation>Archived test</translation>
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
        <translation>Verdict</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stand</source>
        <translation>Stand</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>QA</source>
        <translation>QA</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Marks</source>
        <translation>Marks</translation>
    </message>
</context>
<context>
    <name>rb::ui::ArchiveTrendChart</name>
    <message>
        <location filename="../../ui/browser/archive_trend_chart.cpp" line="+39"/>
        <source>Model %1: σ and U of every archived test</source>
        <translation>Model %1: σ and U of every archived test</translation>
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
        <translation>outside the limits</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>mean σ of accepted</source>
        <translation>mean σ of accepted</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>control limits (mean ± 3 sd)</source>
        <translation>control limits (mean ± 3 sd)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>test date (UTC)</source>
        <translation>test date (UTC)</translation>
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
        <translation>Operating conditions</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The ship roll the stand is to reproduce: load a field record, measure it now with the connected sensor, or model it from a sea state and the ship.</source>
        <translation>The ship roll the stand is to reproduce: load a field record, measure it now with the connected sensor, or model it from a sea state and the ship.</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+3"/>
        <source>frequency, Hz</source>
        <translation>frequency, Hz</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>amplitude, °</source>
        <translation>amplitude, °</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>PSD, °²/Hz</source>
        <translation>PSD, °²/Hz</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Source</source>
        <translation>Source</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Field record (CSV)</source>
        <translation>&amp;Field record (CSV)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Measure now with the sensor</source>
        <translation>&amp;Measure now with the sensor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sea &amp;model</source>
        <translation>Sea &amp;model</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+125"/>
        <source>Field record</source>
        <translation>Field record</translation>
    </message>
    <message>
        <location line="-124"/>
        <source>Records (*.csv *.txt);;All files (*)</source>
        <translation>Records (*.csv *.txt);;All files (*)</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+23"/>
        <location line="+2"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="-24"/>
        <source>File</source>
        <translation>File</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Angle column</source>
        <translation>Angle column</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Measure for</source>
        <translation>Measure for</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Compute spectrum</source>
        <translation>&amp;Compute spectrum</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>JONSWAP</source>
        <translation>JONSWAP</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Pierson–Moskowitz (ITTC)</source>
        <translation>Pierson–Moskowitz (ITTC)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source> m</source>
        <translation> m</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Sea spectrum</source>
        <translation>Sea spectrum</translation>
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
        <translation>Roll period</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll damping ζ</source>
        <translation>Roll damping ζ</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>Compute the spectrum of the operating conditions first.</source>
        <translation>Compute the spectrum of the operating conditions first.</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>The field record %1 holds %2 samples; its spectrum needs at least %3.</source>
        <translation>The field record %1 holds %2 samples; its spectrum needs at least %3.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>The field record %1 cannot be analysed: %2</source>
        <translation>The field record %1 cannot be analysed: %2</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Choose the field record file.</source>
        <translation>Choose the field record file.</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>Sea model</source>
        <translation>Sea model</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>%1, Hs %2 m, Tp %3 s; roll period %4 s, damping %5</source>
        <translation>%1, Hs %2 m, Tp %3 s; roll period %4 s, damping %5</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/conditions_page_show.cpp" line="+16"/>
        <source>amplitude</source>
        <translation>amplitude</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>PSD</source>
        <translation>PSD</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>%1 — significant amplitude 2√m0 = %2°, σ = %3°, peak period %4 s, mean period %5 s, 95 % of the variance in %6–%7 Hz</source>
        <translation>%1 — significant amplitude 2√m0 = %2°, σ = %3°, peak period %4 s, mean period %5 s, 95 % of the variance in %6–%7 Hz</translation>
    </message>
    <message>
        <location line="+14"/>
        <location line="+21"/>
        <source>Measure now</source>
        <translation>Measure now</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>measured now with %1</source>
        <translation>measured now with %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>measured now</source>
        <translation>measured now</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>The sensor link was lost: %1</source>
        <translation>The sensor link was lost: %1</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/conditions_page_lever.cpp" line="+20"/>
        <source>not given</source>
        <translation>not given</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Lever arm: the sensor&apos;s height above the roll axis</source>
        <translation>Lever arm: the sensor&apos;s height above the roll axis</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>on the stand, m</source>
        <translation>on the stand, m</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>on the ship, m</source>
        <translation>on the ship, m</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>(both given: the prediction moves H from the one to the other)</source>
        <translation>(both given: the prediction moves H from the one to the other)</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>The lever arm %1 (%2) is not a height in m within ±%3 m.</source>
        <translation>The lever arm %1 (%2) is not a height in m within ±%3 m.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>on the stand</source>
        <translation>on the stand</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>on the ship</source>
        <translation>on the ship</translation>
    </message>
</context>
<context>
    <name>rb::ui::ConnectionCheck</name>
    <message>
        <location filename="../../ui/wizard/connection_check.cpp" line="+26"/>
        <source>Stand: %1 %2, serial %3</source>
        <translation>Stand: %1 %2, serial %3</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stand: %1</source>
        <translation>Stand: %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Stand limits: ±%1°, %2°/s, %3°/s²</source>
        <translation>Stand limits: ±%1°, %2°/s, %3°/s²</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Sensor: %1</source>
        <translation>Sensor: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Sensor: %1, roll %2°</source>
        <translation>Sensor: %1, roll %2°</translation>
    </message>
    <message>
        <location line="+17"/>
        <source>Stand: no answer</source>
        <translation>Stand: no answer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor: opened, but no samples arrived</source>
        <translation>Sensor: opened, but no samples arrived</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor: no answer</source>
        <translation>Sensor: no answer</translation>
    </message>
</context>
<context>
    <name>rb::ui::DeviceSettingsDialog</name>
    <message>
        <location filename="../../ui/main/device_settings_dialog.cpp" line="+26"/>
        <source>Device settings</source>
        <translation>Device settings</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stand (serial)</source>
        <translation>Stand (serial)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stand (simulated)</source>
        <translation>Stand (simulated)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor (serial)</source>
        <translation>Sensor (serial)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sensor (simulated)</source>
        <translation>Sensor (simulated)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>&amp;Test connection</source>
        <translation>&amp;Test connection</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Nothing was saved. %1 (tab &quot;%2&quot;)</source>
        <translation>Nothing was saved. %1 (tab &quot;%2&quot;)</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Connecting…</source>
        <translation>Connecting…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Connected.</source>
        <translation>Connected.</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Not connected.</source>
        <translation>Not connected.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Not connected: %1</source>
        <translation>Not connected: %1</translation>
    </message>
</context>
<context>
    <name>rb::ui::ImoProfilePage</name>
    <message>
        <location filename="../../ui/wizard/imo_profile_page.cpp" line="+56"/>
        <location line="+244"/>
        <source>IMO MSC.363(92) profile</source>
        <translation>IMO MSC.363(92) profile</translation>
    </message>
    <message>
        <location line="-242"/>
        <source>The type test of an electronic inclinometer (imo-msc363): static heel, regular roll and irregular roll, the instrument&apos;s HRM readings against the stand. The defaults are RollBench&apos;s; set them from the laboratory&apos;s copy of the standard.</source>
        <translation>The type test of an electronic inclinometer (imo-msc363): static heel, regular roll and irregular roll, the instrument&apos;s HRM readings against the stand. The defaults are RollBench&apos;s; set them from the laboratory&apos;s copy of the standard.</translation>
    </message>
    <message>
        <location line="+27"/>
        <source>Static heel</source>
        <translation>Static heel</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Heel angles in degrees, e.g. 5, 10, -5, -10, 0</source>
        <translation>Heel angles in degrees, e.g. 5, 10, -5, -10, 0</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+1"/>
        <location line="+18"/>
        <location line="+11"/>
        <location line="+16"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="-44"/>
        <source>Heel steps, °</source>
        <translation>Heel steps, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Transition</source>
        <translation>Transition</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Settling</source>
        <translation>Settling</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Reading hold</source>
        <translation>Reading hold</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Regular roll</source>
        <translation>Regular roll</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Roll periods in seconds, e.g. 4, 8, 12</source>
        <translation>Roll periods in seconds, e.g. 4, 8, 12</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll amplitudes in degrees, e.g. 2, 5, 10, 15</source>
        <translation>Roll amplitudes in degrees, e.g. 2, 5, 10, 15</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Roll periods, s</source>
        <translation>Roll periods, s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll amplitudes, °</source>
        <translation>Roll amplitudes, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Steady cycles</source>
        <translation>Steady cycles</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rest between runs</source>
        <translation>Rest between runs</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Irregular roll</source>
        <translation>Irregular roll</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The operating conditions&apos; spectrum scaled to this RMS roll; 0 keeps its level</source>
        <translation>The operating conditions&apos; spectrum scaled to this RMS roll; 0 keeps its level</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Duration</source>
        <translation>Duration</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS roll</source>
        <translation>RMS roll</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Limits and decision</source>
        <translation>Limits and decision</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>guarded acceptance (ILAC-G8)</source>
        <translation>guarded acceptance (ILAC-G8)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>simple acceptance</source>
        <translation>simple acceptance</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Angle limit: % of reading, at least</source>
        <translation>Angle limit: % of reading, at least</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time limit: % of reading, at least</source>
        <translation>Time limit: % of reading, at least</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Decision rule</source>
        <translation>Decision rule</translation>
    </message>
    <message>
        <location line="+42"/>
        <source>Stand time: static heel %1 s, regular roll %2 s, irregular roll %3 s; %4 min in all (about %5 min at %6×).</source>
        <translation>Stand time: static heel %1 s, regular roll %2 s, irregular roll %3 s; %4 min in all (about %5 min at %6×).</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Not a profile yet: %1</source>
        <translation>Not a profile yet: %1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Heel steps</source>
        <translation>Heel steps</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll periods</source>
        <translation>Roll periods</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll amplitudes</source>
        <translation>Roll amplitudes</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1: &quot;%2&quot; is not a list of numbers (e.g. 5, 10, -5).</source>
        <translation>%1: &quot;%2&quot; is not a list of numbers (e.g. 5, 10, -5).</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>The profile&apos;s parameters: %1</source>
        <translation>The profile&apos;s parameters: %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The irregular roll needs the operating conditions&apos; spectrum.</source>
        <translation>The irregular roll needs the operating conditions&apos; spectrum.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Building the profile&apos;s stand programs…</source>
        <translation>Building the profile&apos;s stand programs…</translation>
    </message>
</context>
<context>
    <name>rb::ui::LabSettingsDialog</name>
    <message>
        <location filename="../../ui/main/lab_settings_dialog.cpp" line="+17"/>
        <source>Lab settings</source>
        <translation>Lab settings</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>One person per line</source>
        <translation>One person per line</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>empty: a self-signed test certificate</source>
        <translation>empty: a self-signed test certificate</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Browse…</source>
        <translation>Browse…</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Signing certificate</source>
        <translation>Signing certificate</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>PKCS#12 (*.p12 *.pfx)</source>
        <translation>PKCS#12 (*.p12 *.pfx)</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Lab name *</source>
        <translation>Lab name *</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Address *</source>
        <translation>Address *</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Authorising persons</source>
        <translation>Authorising persons</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Certificate</source>
        <translation>Certificate</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session folder *</source>
        <translation>Session folder *</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Lab name</source>
        <translation>Lab name</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Address</source>
        <translation>Address</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session folder</source>
        <translation>Session folder</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Please fill in the required fields: %1.</source>
        <translation>Please fill in the required fields: %1.</translation>
    </message>
</context>
<context>
    <name>rb::ui::LinearityChart</name>
    <message>
        <location filename="../../ui/plots/linearity_chart.cpp" line="+35"/>
        <source>Gain K against period</source>
        <translation>Gain K against period</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>fail</source>
        <translation>fail</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>±%1°</source>
        <translation>±%1°</translation>
    </message>
    <message>
        <location line="-44"/>
        <source>period T, s</source>
        <translation>period T, s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>gain K</source>
        <translation>gain K</translation>
    </message>
    <message>
        <location line="+61"/>
        <source>1 − tolerance</source>
        <translation>1 − tolerance</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>1 + tolerance</source>
        <translation>1 + tolerance</translation>
    </message>
</context>
<context>
    <name>rb::ui::LinearityPage</name>
    <message>
        <location filename="../../ui/wizard/linearity_page.cpp" line="+31"/>
        <location filename="../../ui/wizard/linearity_page_run.cpp" line="+58"/>
        <location line="+60"/>
        <source>Linearity</source>
        <translation>Linearity</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stage 1: harmonic motion over a grid of periods and amplitudes. The gain K = |Y|/|X| of each point from a least-squares sine fit; the channel is linear when every |K − 1| is within the tolerance.</source>
        <translation>Stage 1: harmonic motion over a grid of periods and amplitudes. The gain K = |Y|/|X| of each point from a least-squares sine fit; the channel is linear when every |K − 1| is within the tolerance.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Grid</source>
        <translation>Grid</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Skip stage 1 (stated as a deviation in the protocol)</source>
        <translation>Skip stage 1 (stated as a deviation in the protocol)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Run linearity</source>
        <translation>&amp;Run linearity</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Stop</source>
        <translation>&amp;Stop</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the linearity grid was stopped by the operator</source>
        <translation>the linearity grid was stopped by the operator</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Periods, s</source>
        <translation>Periods, s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Amplitudes, °</source>
        <translation>Amplitudes, °</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Cycles per point</source>
        <translation>Cycles per point</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Tolerance on |K − 1|</source>
        <translation>Tolerance on |K − 1|</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>time, s</source>
        <translation>time, s</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>angle, °</source>
        <translation>angle, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stand x</source>
        <translation>stand x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sensor y</source>
        <translation>sensor y</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>Run the linearity grid, or skip stage 1.</source>
        <translation>Run the linearity grid, or skip stage 1.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Periods and amplitudes must be lists of positive numbers, e.g. 3, 5, 7, 10.</source>
        <translation>Periods and amplitudes must be lists of positive numbers, e.g. 3, 5, 7, 10.</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>The grid point T = %1 s, A = ±%2° lies outside the stand&apos;s frequency band %3–%4 Hz. Nothing was run.</source>
        <translation>The grid point T = %1 s, A = ±%2° lies outside the stand&apos;s frequency band %3–%4 Hz. Nothing was run.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The grid point T = %1 s, A = ±%2° needs ±%3° of angle; the stand allows ±%4°. Nothing was run.</source>
        <translation>The grid point T = %1 s, A = ±%2° needs ±%3° of angle; the stand allows ±%4°. Nothing was run.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The grid point T = %1 s, A = ±%2° needs %3°/s of rate; the stand allows %4°/s. Nothing was run.</source>
        <translation>The grid point T = %1 s, A = ±%2° needs %3°/s of rate; the stand allows %4°/s. Nothing was run.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The grid point T = %1 s, A = ±%2° needs %3°/s² of acceleration; the stand allows %4°/s². Nothing was run.</source>
        <translation>The grid point T = %1 s, A = ±%2° needs %3°/s² of acceleration; the stand allows %4°/s². Nothing was run.</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Point %1 of %2; about %3:%4 left</source>
        <translation>Point %1 of %2; about %3:%4 left</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/linearity_page_run.cpp" line="-70"/>
        <location line="+4"/>
        <source>linearity T = %1 s, A = %2°</source>
        <translation>linearity T = %1 s, A = %2°</translation>
    </message>
    <message>
        <location line="-1"/>
        <source>Running %1…</source>
        <translation>Running %1…</translation>
    </message>
    <message>
        <location line="+48"/>
        <source>Linearity fit</source>
        <translation>Linearity fit</translation>
    </message>
    <message>
        <location line="-22"/>
        <source>The run at T = %1 s, A = %2° did not complete: %3</source>
        <translation>The run at T = %1 s, A = %2° did not complete: %3</translation>
    </message>
    <message>
        <location line="-7"/>
        <source>The linearity run cannot start: %1.</source>
        <translation>The linearity run cannot start: %1.</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>The linearity grid was stopped.</source>
        <translation>The linearity grid was stopped.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>stage 1 of the test</source>
        <translation>stage 1 of the test</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>K = %1 ± %2 over %3 points: linear within the tolerance</source>
        <translation>K = %1 ± %2 over %3 points: linear within the tolerance</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>K = %1 ± %2 over %3 points: NOT linear within the tolerance</source>
        <translation>K = %1 ± %2 over %3 points: NOT linear within the tolerance</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>T = %1 s</source>
        <translation>T = %1 s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>K at ±%1°</source>
        <translation>K at ±%1°</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>phase %1°, residual %2°, THD %3 %</source>
        <translation>phase %1°, residual %2°, THD %3 %</translation>
    </message>
</context>
<context>
    <name>rb::ui::MainWindow</name>
    <message>
        <location filename="../../ui/main/main_window.cpp" line="+43"/>
        <source>RollBench — dynamic error of navigation sensors</source>
        <translation>RollBench — dynamic error of navigation sensors</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Verification</source>
        <translation>Verification</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>RollBench %1 (git %2)</source>
        <translation>RollBench %1 (git %2)</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&lt;h2&gt;RollBench&lt;/h2&gt;&lt;p&gt;Tests the dynamic error of inclinometers, gyro verticals and other navigation sensors under ship roll reproduced on a motion stand (Gryazin &amp;amp; Belova, 2023).&lt;/p&gt;</source>
        <translation>&lt;h2&gt;RollBench&lt;/h2&gt;&lt;p&gt;Tests the dynamic error of inclinometers, gyro verticals and other navigation sensors under ship roll reproduced on a motion stand (Gryazin &amp;amp; Belova, 2023).&lt;/p&gt;</translation>
    </message>
    <message>
        <location line="+7"/>
        <location filename="../../ui/main/main_window_menus.cpp" line="+26"/>
        <source>&amp;New test…</source>
        <translation>&amp;New test…</translation>
    </message>
    <message>
        <location line="+2"/>
        <location filename="../../ui/main/main_window_menus.cpp" line="+2"/>
        <source>&amp;Open session…</source>
        <translation>&amp;Open session…</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../../ui/main/main_window_menus.cpp" line="+4"/>
        <source>Session &amp;browser</source>
        <translation>Session &amp;browser</translation>
    </message>
    <message>
        <location line="+9"/>
        <location filename="../../ui/main/main_window_menus.cpp" line="-3"/>
        <source>&amp;Recent sessions</source>
        <translation>&amp;Recent sessions</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>A test is open; finish or cancel it before a new one.</source>
        <translation>A test is open; finish or cancel it before a new one.</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>Open session</source>
        <translation>Open session</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>RollBench sessions (*.rbsession)</source>
        <translation>RollBench sessions (*.rbsession)</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>RollBench — %1 (read-only)</source>
        <translation>RollBench — %1 (read-only)</translation>
    </message>
    <message>
        <location filename="../../ui/main/main_window_menus.cpp" line="-5"/>
        <source>&amp;File</source>
        <translation>&amp;File</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>&amp;Quit</source>
        <translation>&amp;Quit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>&amp;Settings</source>
        <translation>&amp;Settings</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Devices…</source>
        <translation>&amp;Devices…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Lab…</source>
        <translation>&amp;Lab…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lan&amp;guage</source>
        <translation>Lan&amp;guage</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Follow the system</source>
        <translation>Follow the system</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>&amp;Help</source>
        <translation>&amp;Help</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>&amp;About RollBench</source>
        <translation>&amp;About RollBench</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>About RollBench</source>
        <translation>About RollBench</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&lt;p&gt;&lt;b&gt;RollBench %1&lt;/b&gt; (git %2)&lt;/p&gt;&lt;p&gt;Measures the dynamic error of navigation sensors under ship motion reproduced on a motion stand, by the method of D. G. Gryazin and O. O. Belova (2023).&lt;/p&gt;</source>
        <translation>&lt;p&gt;&lt;b&gt;RollBench %1&lt;/b&gt; (git %2)&lt;/p&gt;&lt;p&gt;Measures the dynamic error of navigation sensors under ship motion reproduced on a motion stand, by the method of D. G. Gryazin and O. O. Belova (2023).&lt;/p&gt;</translation>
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
        <translation>Pan</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag to pan, wheel to zoom</source>
        <translation>Drag to pan, wheel to zoom</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Zoom box</source>
        <translation>Zoom box</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Drag a box to zoom into it</source>
        <translation>Drag a box to zoom into it</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Fit</source>
        <translation>Fit</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Show all the data</source>
        <translation>Show all the data</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Markers</source>
        <translation>Markers</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Click to place markers A and B; shows Δx, Δy, 1/Δx</source>
        <translation>Click to place markers A and B; shows Δx, Δy, 1/Δx</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Peaks</source>
        <translation>Peaks</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Label the largest peaks in view</source>
        <translation>Label the largest peaks in view</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Image…</source>
        <translation>Image…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export the plot as PNG, SVG or PDF</source>
        <translation>Export the plot as PNG, SVG or PDF</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>CSV…</source>
        <translation>CSV…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Export the plotted data as CSV</source>
        <translation>Export the plotted data as CSV</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+5"/>
        <source>Export plotted data</source>
        <translation>Export plotted data</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>CSV file (*.csv)</source>
        <translation>CSV file (*.csv)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The data could not be written to %1.</source>
        <translation>The data could not be written to %1.</translation>
    </message>
</context>
<context>
    <name>rb::ui::PlotView</name>
    <message>
        <location filename="../../ui/plots/plot_view.cpp" line="+221"/>
        <source>Fit to data</source>
        <translation>Fit to data</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Logarithmic y axis</source>
        <translation>Logarithmic y axis</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Export as PNG, SVG or PDF…</source>
        <translation>Export as PNG, SVG or PDF…</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+5"/>
        <source>Export plot</source>
        <translation>Export plot</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</source>
        <translation>PNG image (*.png);;SVG drawing (*.svg);;PDF document (*.pdf)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The plot could not be written to %1.</source>
        <translation>The plot could not be written to %1.</translation>
    </message>
</context>
<context>
    <name>rb::ui::ProgramPage</name>
    <message>
        <location filename="../../ui/wizard/program_page.cpp" line="+35"/>
        <location line="+182"/>
        <source>Stand program</source>
        <translation>Stand program</translation>
    </message>
    <message>
        <location line="-180"/>
        <source>A multisine whose spectrum matches the target in every band, on whole cycles, within the stand&apos;s limits. Edit the harmonics if needed; a trial run equalises the program to what the stand really does.</source>
        <translation>A multisine whose spectrum matches the target in every band, on whole cycles, within the stand&apos;s limits. Edit the harmonics if needed; a trial run equalises the program to what the stand really does.</translation>
    </message>
    <message>
        <location line="+7"/>
        <location line="+10"/>
        <source>frequency, Hz</source>
        <translation>frequency, Hz</translation>
    </message>
    <message>
        <location line="-10"/>
        <source>amplitude, °</source>
        <translation>amplitude, °</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>phase, rad</source>
        <translation>phase, rad</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>time, s</source>
        <translation>time, s</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>angle, °</source>
        <translation>angle, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <location filename="../../ui/wizard/program_page_view.cpp" line="+45"/>
        <source>program</source>
        <translation>program</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>PSD, °²/Hz</source>
        <translation>PSD, °²/Hz</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Waveform</source>
        <translation>Waveform</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Predicted vs target</source>
        <translation>Predicted vs target</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Synthesis</source>
        <translation>Synthesis</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>multisine</source>
        <translation>multisine</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>waveform (replay the field record)</source>
        <translation>waveform (replay the field record)</translation>
    </message>
    <message>
        <location line="+5"/>
        <location line="+2"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>minimum crest factor</source>
        <translation>minimum crest factor</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>random</source>
        <translation>random</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>&amp;Synthesise</source>
        <translation>&amp;Synthesise</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Trial run and equalise</source>
        <translation>&amp;Trial run and equalise</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Sto&amp;p</source>
        <translation>Sto&amp;p</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the trial run was stopped by the operator</source>
        <translation>the trial run was stopped by the operator</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>%p% — about %1:%2 left in this trial run</source>
        <translation>%p% — about %1:%2 left in this trial run</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Program</source>
        <translation>Program</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Harmonics</source>
        <translation>Harmonics</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Duration</source>
        <translation>Duration</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Ramps</source>
        <translation>Ramps</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Phases</source>
        <translation>Phases</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Seed</source>
        <translation>Seed</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Synthesise a program first.</source>
        <translation>Synthesise a program first.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The program exceeds the stand&apos;s limits; lower the amplitudes.</source>
        <translation>The program exceeds the stand&apos;s limits; lower the amplitudes.</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/program_page_trial.cpp" line="+26"/>
        <source>Equalisation needs a multisine program; a waveform is replayed as it is.</source>
        <translation>Equalisation needs a multisine program; a waveform is replayed as it is.</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+53"/>
        <source>Equalisation</source>
        <translation>Equalisation</translation>
    </message>
    <message>
        <location line="-47"/>
        <source>Trial runs of %1 s each…</source>
        <translation>Trial runs of %1 s each…</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Trial run</source>
        <translation>Trial run</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>trial %1</source>
        <translation>trial %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The trial run cannot start: %1.</source>
        <translation>The trial run cannot start: %1.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>The trial run did not complete: %1</source>
        <translation>The trial run did not complete: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>The trial run recorded no stand feedback.</source>
        <translation>The trial run recorded no stand feedback.</translation>
    </message>
    <message>
        <location line="+23"/>
        <source>trial %1: level error up to %2 dB, phase error up to %3°</source>
        <translation>trial %1: level error up to %2 dB, phase error up to %3°</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>✔ equalised: the stand reproduces every harmonic within ±1 dB</source>
        <translation>✔ equalised: the stand reproduces every harmonic within ±1 dB</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>✘ not within ±1 dB after %1 trial runs</source>
        <translation>✘ not within ±1 dB after %1 trial runs</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/program_page_view.cpp" line="-4"/>
        <source>target</source>
        <translation>target</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Row %1: &apos;%2&apos; is not a valid amplitude.</source>
        <translation>Row %1: &apos;%2&apos; is not a valid amplitude.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Row %1: &apos;%2&apos; is not a valid phase.</source>
        <translation>Row %1: &apos;%2&apos; is not a valid phase.</translation>
    </message>
    <message>
        <location line="+59"/>
        <source>angle %1° of ±%2° (%3 %)</source>
        <translation>angle %1° of ±%2° (%3 %)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>rate %1°/s of %2°/s (%3 %)</source>
        <translation>rate %1°/s of %2°/s (%3 %)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>acceleration %1°/s² of %2°/s² (%3 %)</source>
        <translation>acceleration %1°/s² of %2°/s² (%3 %)</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>band variances within %1 dB of the target</source>
        <translation>band variances within %1 dB of the target</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>crest factor %1</source>
        <translation>crest factor %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>amplitudes were scaled down to fit the limits</source>
        <translation>amplitudes were scaled down to fit the limits</translation>
    </message>
</context>
<context>
    <name>rb::ui::ProtocolPage</name>
    <message>
        <location filename="../../ui/wizard/protocol_page.cpp" line="+32"/>
        <source>Sign the protocol</source>
        <translation>Sign the protocol</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Password of the lab&apos;s certificate database (%1):</source>
        <translation>Password of the lab&apos;s certificate database (%1):</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Wrong password. Password of the lab&apos;s certificate database (%1):</source>
        <translation>Wrong password. Password of the lab&apos;s certificate database (%1):</translation>
    </message>
    <message>
        <location line="+17"/>
        <location line="+172"/>
        <source>Protocol</source>
        <translation>Protocol</translation>
    </message>
    <message>
        <location line="-170"/>
        <source>The test protocol from the session: preview it, sign it with the lab&apos;s certificate and export it. Finish saves the session.</source>
        <translation>The test protocol from the session: preview it, sign it with the lab&apos;s certificate and export it. Finish saves the session.</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Sign with the lab&apos;s certificate</source>
        <translation>Sign with the lab&apos;s certificate</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Issue protocol</source>
        <translation>&amp;Issue protocol</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Export…</source>
        <translation>&amp;Export…</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Authorised by</source>
        <translation>Authorised by</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Language</source>
        <translation>Language</translation>
    </message>
    <message>
        <location line="+52"/>
        <source>the protocol will say &quot;not stated&quot; in its place, and ISO/IEC 17025 7.8.2.1 requires it on every report.</source>
        <translation>the protocol will say &quot;not stated&quot; in its place, and ISO/IEC 17025 7.8.2.1 requires it on every report.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The laboratory&apos;s name and address are not set (Settings → Lab…): %1</source>
        <translation>The laboratory&apos;s name and address are not set (Settings → Lab…): %1</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The laboratory&apos;s name is not set (Settings → Lab…): %1</source>
        <translation>The laboratory&apos;s name is not set (Settings → Lab…): %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The laboratory&apos;s address is not set (Settings → Lab…): %1</source>
        <translation>The laboratory&apos;s address is not set (Settings → Lab…): %1</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Issue the protocol first.</source>
        <translation>Issue the protocol first.</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>re-issued from the test wizard</source>
        <translation>re-issued from the test wizard</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Not issued: signing needs the password of the lab&apos;s certificate database.</source>
        <translation>Not issued: signing needs the password of the lab&apos;s certificate database.</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>Issuing the protocol…</source>
        <translation>Issuing the protocol…</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>Lab certificate</source>
        <translation>Lab certificate</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Password of the lab&apos;s certificate %1:</source>
        <translation>Password of the lab&apos;s certificate %1:</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Not issued: the password of the lab&apos;s certificate was not given.</source>
        <translation>Not issued: the password of the lab&apos;s certificate was not given.</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/protocol_page_preview.cpp" line="+19"/>
        <source>conforms</source>
        <translation>conforms</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>does not conform</source>
        <translation>does not conform</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>inconclusive</source>
        <translation>inconclusive</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>no statement</source>
        <translation>no statement</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>Protocol %1, %2 pages: %3</source>
        <translation>Protocol %1, %2 pages: %3</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Statement of conformity: %1</source>
        <translation>Statement of conformity: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Deviation: %1</source>
        <translation>Deviation: %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Not signed.</source>
        <translation>Not signed.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>✔ Signature valid, signed by %1</source>
        <translation>✔ Signature valid, signed by %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The certificate is a self-signed test certificate; the protocol says so.</source>
        <translation>The certificate is a self-signed test certificate; the protocol says so.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>✘ Signature NOT valid: %1</source>
        <translation>✘ Signature NOT valid: %1</translation>
    </message>
    <message>
        <location line="+8"/>
        <location line="+41"/>
        <location line="+4"/>
        <source>Export protocol</source>
        <translation>Export protocol</translation>
    </message>
    <message>
        <location line="-44"/>
        <source>PDF (*.pdf)</source>
        <translation>PDF (*.pdf)</translation>
    </message>
    <message>
        <location line="+31"/>
        <source>Exported to %1.</source>
        <translation>Exported to %1.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Not exported: %1 is the protocol itself; choose another file.</source>
        <translation>Not exported: %1 is the protocol itself; choose another file.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>The protocol could not be copied to %1.</source>
        <translation>The protocol could not be copied to %1.</translation>
    </message>
</context>
<context>
    <name>rb::ui::QaSummaryChart</name>
    <message>
        <location filename="../../ui/plots/qa_summary_chart.cpp" line="+16"/>
        <source>Dynamic error σ of the listed sessions</source>
        <translation>Dynamic error σ of the listed sessions</translation>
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
        <translation>Recording</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stage 2: the stand reproduces the program while the sensor records on the same clock. The error PSD and σ are estimated live as the record grows.</source>
        <translation>Stage 2: the stand reproduces the program while the sensor records on the same clock. The error PSD and σ are estimated live as the record grows.</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>&amp;Start</source>
        <translation>&amp;Start</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+136"/>
        <source>&amp;Pause view</source>
        <translation>&amp;Pause view</translation>
    </message>
    <message>
        <location line="-133"/>
        <source>Freezes the live plots; the recording goes on</source>
        <translation>Freezes the live plots; the recording goes on</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Abort</source>
        <translation>&amp;Abort</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Stop when U(σ) is within ±</source>
        <translation>Stop when U(σ) is within ±</translation>
    </message>
    <message>
        <location line="+32"/>
        <location line="+4"/>
        <source>time, s</source>
        <translation>time, s</translation>
    </message>
    <message>
        <location line="-4"/>
        <source>angle, °</source>
        <translation>angle, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stand x</source>
        <translation>stand x</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sensor y</source>
        <translation>sensor y</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>error e = y − x, °</source>
        <translation>error e = y − x, °</translation>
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
        <translation>frequency, Hz</translation>
    </message>
    <message>
        <location line="-3"/>
        <source>amplitude, °</source>
        <translation>amplitude, °</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>error PSD, °²/Hz</source>
        <translation>error PSD, °²/Hz</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>record length, s</source>
        <translation>record length, s</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ and 95 % CI, °</source>
        <translation>σ and 95 % CI, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ</source>
        <translation>σ</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CI low</source>
        <translation>CI low</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>CI high</source>
        <translation>CI high</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>Estimate and link health</source>
        <translation>Estimate and link health</translation>
    </message>
    <message>
        <location line="+38"/>
        <source>The recording is still running.</source>
        <translation>The recording is still running.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Start the recording; the results need it.</source>
        <translation>Start the recording; the results need it.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Sealing the session file…</source>
        <translation>Sealing the session file…</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&amp;Resume view</source>
        <translation>&amp;Resume view</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Stopped before the next part: %1</source>
        <translation>Stopped before the next part: %1</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Abort requested: the stand ramps down, the record is kept.</source>
        <translation>Abort requested: the stand ramps down, the record is kept.</translation>
    </message>
    <message>
        <location line="-17"/>
        <source>aborted by the operator</source>
        <translation>aborted by the operator</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/recording_page_run.cpp" line="-113"/>
        <location line="+50"/>
        <source>opening</source>
        <translation>opening</translation>
    </message>
    <message>
        <location line="-49"/>
        <source>uploading the program</source>
        <translation>uploading the program</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>pre-roll</source>
        <translation>pre-roll</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>running</source>
        <translation>running</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>stopping</source>
        <translation>stopping</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>done</source>
        <translation>done</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>the stand started the run</source>
        <translation>the stand started the run</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the program finished</source>
        <translation>the program finished</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the stand is at rest after a controlled stop</source>
        <translation>the stand is at rest after a controlled stop</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the servo met an angle, rate or acceleration limit</source>
        <translation>the servo met an angle, rate or acceleration limit</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>the stand&apos;s watchdog: no command for over 1 s, ramping down</source>
        <translation>the stand&apos;s watchdog: no command for over 1 s, ramping down</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>emergency stop</source>
        <translation>emergency stop</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>drive fault, ramping down</source>
        <translation>drive fault, ramping down</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stand event %1: %2</source>
        <translation>stand event %1: %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>static heel</source>
        <translation>static heel</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>regular roll</source>
        <translation>regular roll</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>irregular roll</source>
        <translation>irregular roll</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>stand</source>
        <translation>stand</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>health</source>
        <translation>health</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>link</source>
        <translation>link</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>fault</source>
        <translation>fault</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>abort</source>
        <translation>abort</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>alarm</source>
        <translation>alarm</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>warning</source>
        <translation>warning</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>%1 s  %2: %3</source>
        <translation>%1 s  %2: %3</translation>
    </message>
    <message>
        <location line="+34"/>
        <source>Part %1 of %2: %3</source>
        <translation>Part %1 of %2: %3</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>dynamic error</source>
        <translation>dynamic error</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The recording cannot start: %1.</source>
        <translation>The recording cannot start: %1.</translation>
    </message>
    <message>
        <location line="+93"/>
        <source>elapsed %1, remaining %2</source>
        <translation>elapsed %1, remaining %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>sensor %1 Hz: %2 good, %3 bad, %4 missing frames; stand %5 Hz, %6 gaps</source>
        <translation>sensor %1 Hz: %2 good, %3 bad, %4 missing frames; stand %5 Hz, %6 gaps</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>ALARM at %1 s: %2</source>
        <translation>ALARM at %1 s: %2</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>WARNING at %1 s: %2</source>
        <translation>WARNING at %1 s: %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>σ = %1° (95 % CI %2–%3°), bias %4°, after %5 s</source>
        <translation>σ = %1° (95 % CI %2–%3°), bias %4°, after %5 s</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>error PSD</source>
        <translation>error PSD</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>target</source>
        <translation>target</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>reproduced</source>
        <translation>reproduced</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>U(σ) is within ±%1 % of σ: stopping.</source>
        <translation>U(σ) is within ±%1 % of σ: stopping.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stopped automatically: the expanded uncertainty U(σ) is within ±%1 % of σ</source>
        <translation>stopped automatically: the expanded uncertainty U(σ) is within ±%1 % of σ</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>The instrument sent no HRM sentence during &quot;%1&quot;: the profile&apos;s criteria need its HRM (IEC 61162-1) beside the angle sentence. The parts left were not run.</source>
        <translation>The instrument sent no HRM sentence during &quot;%1&quot;: the profile&apos;s criteria need its HRM (IEC 61162-1) beside the angle sentence. The parts left were not run.</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>elapsed %1; the run has ended</source>
        <translation>elapsed %1; the run has ended</translation>
    </message>
    <message>
        <location line="-23"/>
        <source>completed</source>
        <translation>completed</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>interrupted</source>
        <translation>interrupted</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>failed</source>
        <translation>failed</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run %1.</source>
        <translation>Run %1.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Run %1: %2</source>
        <translation>Run %1: %2</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>The run was interrupted (%1); the session keeps what was recorded.</source>
        <translation>The run was interrupted (%1); the session keeps what was recorded.</translation>
    </message>
</context>
<context>
    <name>rb::ui::RestPage</name>
    <message>
        <location filename="../../ui/wizard/rest_page.cpp" line="+18"/>
        <location filename="../../ui/wizard/rest_page_run.cpp" line="+73"/>
        <location line="+57"/>
        <source>Sensor at rest</source>
        <translation>Sensor at rest</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Optional, before stage 1: the stand holds still at 0° while the sensor is recorded. Its Allan deviation gives the noise terms (IEEE Std 952), and its slow wander enters the uncertainty budget of σ.</source>
        <translation>Optional, before stage 1: the stand holds still at 0° while the sensor is recorded. Its Allan deviation gives the noise terms (IEEE Std 952), and its slow wander enters the uncertainty budget of σ.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Rest record</source>
        <translation>Rest record</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Skip the rest step</source>
        <translation>Skip the rest step</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Record at rest</source>
        <translation>&amp;Record at rest</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Stop</source>
        <translation>&amp;Stop</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the rest record was stopped by the operator</source>
        <translation>the rest record was stopped by the operator</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Duration, min (device time)</source>
        <translation>Duration, min (device time)</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>time, s</source>
        <translation>time, s</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>angle, °</source>
        <translation>angle, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>sensor y</source>
        <translation>sensor y</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Record the sensor at rest, or skip the rest step.</source>
        <translation>Record the sensor at rest, or skip the rest step.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Noise term</source>
        <translation>Noise term</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Value</source>
        <translation>Value</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Unit</source>
        <translation>Unit</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>not supported by the data</source>
        <translation>not supported by the data</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>White angle noise N (slope −½)</source>
        <translation>White angle noise N (slope −½)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>°·s^½</source>
        <translation>°·s^½</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Bias instability B (slope 0)</source>
        <translation>Bias instability B (slope 0)</translation>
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
        <translation>τ of the lowest deviation</translation>
    </message>
    <message>
        <location line="+1"/>
        <location line="+6"/>
        <source>s</source>
        <translation>s</translation>
    </message>
    <message>
        <location line="-5"/>
        <source>Random walk K (slope +½)</source>
        <translation>Random walk K (slope +½)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>°/s^½</source>
        <translation>°/s^½</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Lowest Allan deviation</source>
        <translation>Lowest Allan deviation</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Record</source>
        <translation>Record</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sample rate</source>
        <translation>Sample rate</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Hz</source>
        <translation>Hz</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/rest_page_run.cpp" line="-54"/>
        <source>sensor at rest</source>
        <translation>sensor at rest</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The rest record cannot start: %1.</source>
        <translation>The rest record cannot start: %1.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Recording the sensor at rest…</source>
        <translation>Recording the sensor at rest…</translation>
    </message>
    <message>
        <location line="+20"/>
        <source>The rest record did not complete: %1</source>
        <translation>The rest record did not complete: %1</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Computing the Allan deviation…</source>
        <translation>Computing the Allan deviation…</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Allan deviation</source>
        <translation>Allan deviation</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>the sensor at rest, before stage 1</source>
        <translation>the sensor at rest, before stage 1</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Allan deviation of %1 samples at %2 Hz; stored with the session.</source>
        <translation>Allan deviation of %1 samples at %2 Hz; stored with the session.</translation>
    </message>
</context>
<context>
    <name>rb::ui::ResultsPage</name>
    <message>
        <location filename="../../ui/wizard/results_page.cpp" line="+24"/>
        <source>Results</source>
        <translation>Results</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The dynamic error from the session&apos;s raw data: its PSD, RMS σ with the 95 % confidence interval, bias, where it comes from, and the diagnostics.</source>
        <translation>The dynamic error from the session&apos;s raw data: its PSD, RMS σ with the 95 % confidence interval, bias, where it comes from, and the diagnostics.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>frequency, Hz</source>
        <translation>frequency, Hz</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>error PSD, °²/Hz</source>
        <translation>error PSD, °²/Hz</translation>
    </message>
    <message>
        <location line="+25"/>
        <source>none</source>
        <translation>none</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Field trial</source>
        <translation>Field trial</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>σ measured at sea</source>
        <translation>σ measured at sea</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Diagnostics</source>
        <translation>Diagnostics</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Error PSD</source>
        <translation>Error PSD</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Transfer function</source>
        <translation>Transfer function</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>In service</source>
        <translation>In service</translation>
    </message>
    <message>
        <location line="+18"/>
        <source>IMO MSC.363(92) criteria</source>
        <translation>IMO MSC.363(92) criteria</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Analysing…</source>
        <translation>Analysing…</translation>
    </message>
    <message>
        <location line="+45"/>
        <source>No result</source>
        <translation>No result</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Analysis</source>
        <translation>Analysis</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/results_page_show.cpp" line="+18"/>
        <source>low-frequency drift</source>
        <translation>low-frequency drift</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>high-frequency noise</source>
        <translation>high-frequency noise</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>error PSD G(f)</source>
        <translation>error PSD G(f)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Welch cross-check</source>
        <translation>Welch cross-check</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>σ = %1°  (95 % CI %2–%3°)</source>
        <translation>σ = %1°  (95 % CI %2–%3°)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Expanded uncertainty of σ: U = %1° (k = %2 for 95 %, ν_eff = %3; u_c = %4°)</source>
        <translation>Expanded uncertainty of σ: U = %1° (k = %2 for 95 %, ν_eff = %3; u_c = %4°)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Bias (static error, removed): %1°</source>
        <translation>Bias (static error, removed): %1°</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Offset at rest %1° (u = %2°, %3 s of rest); dynamic bias b = %4° (u = %5°)</source>
        <translation>Offset at rest %1° (u = %2°, %3 s of rest); dynamic bias b = %4° (u = %5°)</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Total error √(b² + σ²) = %1° (u = %2°)</source>
        <translation>Total error √(b² + σ²) = %1° (u = %2°)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Error variance %1 °², %2 samples at %3 Hz over %4 s, M = %5 s (%6)</source>
        <translation>Error variance %1 °², %2 samples at %3 Hz over %4 s, M = %5 s (%6)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Motion-correlated error: %1 of the variance (gain and phase errors); noise and drift: %2</source>
        <translation>Motion-correlated error: %1 of the variance (gain and phase errors); noise and drift: %2</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Apparent latency: %1 ms</source>
        <translation>Apparent latency: %1 ms</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>In the working band %1–%2 Hz: σ = %3°; below %4, above %5</source>
        <translation>In the working band %1–%2 Hz: σ = %3°; below %4, above %5</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Cross-checks: sample RMS %1°, Welch %2°</source>
        <translation>Cross-checks: sample RMS %1°, Welch %2°</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>The run was interrupted (%1): the result covers what was recorded.</source>
        <translation>The run was interrupted (%1): the result covers what was recorded.</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>slow part below %1 Hz (offset or drift): %2 of the variance</source>
        <translation>slow part below %1 Hz (offset or drift): %2 of the variance</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>peak at %1 Hz: %2 of the variance</source>
        <translation>peak at %1 Hz: %2 of the variance</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>no flags raised</source>
        <translation>no flags raised</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Enter the σ of a sea trial to compare (the paper: 0.36° on the stand, 0.28° at sea against a fibre-optic INS).</source>
        <translation>Enter the σ of a sea trial to compare (the paper: 0.36° on the stand, 0.28° at sea against a fibre-optic INS).</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Stand σ %1° against sea-trial σ %2°: ratio %3 (the paper: 0.36 / 0.28 = 1.29)</source>
        <translation>Stand σ %1° against sea-trial σ %2°: ratio %3 (the paper: 0.36 / 0.28 = 1.29)</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/results_page_imo.cpp" line="+18"/>
        <source>heel angle</source>
        <translation>heel angle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll period</source>
        <translation>roll period</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll amplitude to port</source>
        <translation>roll amplitude to port</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>roll amplitude to starboard</source>
        <translation>roll amplitude to starboard</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>pass</source>
        <translation>pass</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>fail</source>
        <translation>fail</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>no statement</source>
        <translation>no statement</translation>
    </message>
    <message>
        <location line="+33"/>
        <source>criterion</source>
        <translation>criterion</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>readings</source>
        <translation>readings</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>max
error</source>
        <translation>max
error</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>RMS
error</source>
        <translation>RMS
error</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>binding
error</source>
        <translation>binding
error</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>limit</source>
        <translation>limit</translation>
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
        <translation>decision</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>No criteria: %1</source>
        <translation>No criteria: %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Dynamic error of the heel in the irregular roll (the paper&apos;s method): σ = %1° (U = %2°)</source>
        <translation>Dynamic error of the heel in the irregular roll (the paper&apos;s method): σ = %1° (U = %2°)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Limit and U at the binding reading (the one nearest to, or furthest past, its limit); decision rule: %1.</source>
        <translation>Limit and U at the binding reading (the one nearest to, or furthest past, its limit); decision rule: %1.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>guarded acceptance (ILAC-G8)</source>
        <translation>guarded acceptance (ILAC-G8)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>simple acceptance</source>
        <translation>simple acceptance</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/results_page_prediction.cpp" line="+20"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>not given</source>
        <translation>not given</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>No prediction in service: no operating condition was chosen on the conditions page.</source>
        <translation>No prediction in service: no operating condition was chosen on the conditions page.</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Predicting the error in service…</source>
        <translation>Predicting the error in service…</translation>
    </message>
    <message>
        <location line="+35"/>
        <source>No prediction in service: %1</source>
        <translation>No prediction in service: %1</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Prediction in service — an opinion and interpretation (ISO/IEC 17025 7.8.7), not a measurement result.</source>
        <translation>Prediction in service — an opinion and interpretation (ISO/IEC 17025 7.8.7), not a measurement result.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Operating condition: %1</source>
        <translation>Operating condition: %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Its roll: RMS %1, peak period %2 s</source>
        <translation>Its roll: RMS %1, peak period %2 s</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Predicted σ in service = %1 ± %2 (U, k = %3)</source>
        <translation>Predicted σ in service = %1 ± %2 (U, k = %3)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Of it: from the motion %1, from the noise %2</source>
        <translation>Of it: from the motion %1, from the noise %2</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>H(f) of run %1 covers %2–%3 Hz</source>
        <translation>H(f) of run %1 covers %2–%3 Hz</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>⚠ %1 % of the roll&apos;s variance lies outside that band: not extrapolated, not in the prediction.</source>
        <translation>⚠ %1 % of the roll&apos;s variance lies outside that band: not extrapolated, not in the prediction.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>All of the roll&apos;s variance lies inside that band.</source>
        <translation>All of the roll&apos;s variance lies inside that band.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>⚠ The linearity table shows K changing with amplitude beyond its uncertainty (at %1 s, K spread %2): the linear prediction is approximate, by up to about %3.</source>
        <translation>⚠ The linearity table shows K changing with amplitude beyond its uncertainty (at %1 s, K spread %2): the linear prediction is approximate, by up to about %3.</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Lever arm: on the stand %1, on the ship %2</source>
        <translation>Lever arm: on the stand %1, on the ship %2</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>H moved from the stand&apos;s lever arm to the ship&apos;s.</source>
        <translation>H moved from the stand&apos;s lever arm to the ship&apos;s.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>H not moved (both lever arms are needed): the sensor is assumed mounted on the ship as on the stand.</source>
        <translation>H not moved (both lever arms are needed): the sensor is assumed mounted on the ship as on the stand.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>The paper&apos;s comparison:</source>
        <translation>The paper&apos;s comparison:</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ on the stand %1 (U %2)</source>
        <translation>σ on the stand %1 (U %2)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>σ predicted for the condition %1 (U %2)</source>
        <translation>σ predicted for the condition %1 (U %2)</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>σ of the sea trial %1 (U not given: 0 in E_n)</source>
        <translation>σ of the sea trial %1 (U not given: 0 in E_n)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>σ of the sea trial: enter it beside, under Field trial.</source>
        <translation>σ of the sea trial: enter it beside, under Field trial.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>E_n stand–prediction %1</source>
        <translation>E_n stand–prediction %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>E_n prediction–sea trial %1, stand–sea trial %2</source>
        <translation>E_n prediction–sea trial %1, stand–sea trial %2</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Predicted for the condition: σ %1° (U %2°)</source>
        <translation>Predicted for the condition: σ %1° (U %2°)</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Prediction in service</source>
        <translation>Prediction in service</translation>
    </message>
</context>
<context>
    <name>rb::ui::RunController</name>
    <message>
        <location filename="../../ui/wizard/run_controller.cpp" line="+58"/>
        <source>another run is live</source>
        <translation>another run is live</translation>
    </message>
</context>
<context>
    <name>rb::ui::SessionBrowser</name>
    <message>
        <location filename="../../ui/browser/session_browser.cpp" line="+40"/>
        <source>Folder…</source>
        <translation>Folder…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Session folder</source>
        <translation>Session folder</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Filter: device, serial, verdict…</source>
        <translation>Filter: device, serial, verdict…</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Local folder</source>
        <translation>Local folder</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Archive</source>
        <translation>Archive</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>&amp;Push to archive</source>
        <translation>&amp;Push to archive</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Open</source>
        <translation>&amp;Open</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Compare two</source>
        <translation>&amp;Compare two</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Verify</source>
        <translation>&amp;Verify</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Folder</source>
        <translation>Folder</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Source</source>
        <translation>Source</translation>
    </message>
    <message>
        <location line="+27"/>
        <location line="+7"/>
        <source>Open session</source>
        <translation>Open session</translation>
    </message>
    <message>
        <location line="-7"/>
        <location line="+7"/>
        <source>Select a session in the table first.</source>
        <translation>Select a session in the table first.</translation>
    </message>
    <message>
        <location filename="../../ui/browser/session_browser_actions.cpp" line="+30"/>
        <source>%1 (%2, rev. %3)</source>
        <translation>%1 (%2, rev. %3)</translation>
    </message>
    <message>
        <location line="+12"/>
        <location line="+36"/>
        <source>Compare</source>
        <translation>Compare</translation>
    </message>
    <message>
        <location line="-36"/>
        <source>Select exactly two sessions to compare.</source>
        <translation>Select exactly two sessions to compare.</translation>
    </message>
    <message>
        <location line="+16"/>
        <source>Error PSDs compared</source>
        <translation>Error PSDs compared</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>frequency, Hz</source>
        <translation>frequency, Hz</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>error PSD, °²/Hz</source>
        <translation>error PSD, °²/Hz</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>%1: σ %2°</source>
        <translation>%1: σ %2°</translation>
    </message>
    <message>
        <location filename="../../ui/browser/session_browser_verify.cpp" line="+18"/>
        <source>lab&apos;s signature holds (%1, %2; %3)</source>
        <translation>lab&apos;s signature holds (%1, %2; %3)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>lab&apos;s signature does NOT hold (%1, %2): %3</source>
        <translation>lab&apos;s signature does NOT hold (%1, %2): %3</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>chunks, audit chain and seal intact</source>
        <translation>chunks, audit chain and seal intact</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+43"/>
        <source>carries no signature of the lab (keyless checks only)</source>
        <translation>carries no signature of the lab (keyless checks only)</translation>
    </message>
    <message>
        <location line="-36"/>
        <source>signature valid (%1; %2)</source>
        <translation>signature valid (%1; %2)</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>the session&apos;s data differs from the data this protocol was computed from: the protocol names no session data (an older protocol)</source>
        <translation>the session&apos;s data differs from the data this protocol was computed from: the protocol names no session data (an older protocol)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>the data this protocol was computed from (content digest %1 through analysis %2)</source>
        <translation>the data this protocol was computed from (content digest %1 through analysis %2)</translation>
    </message>
    <message>
        <location line="+37"/>
        <location line="+12"/>
        <source>Verify</source>
        <translation>Verify</translation>
    </message>
    <message>
        <location line="-12"/>
        <source>Select the sessions to verify.</source>
        <translation>Select the sessions to verify.</translation>
    </message>
    <message>
        <location line="-58"/>
        <source>session DAMAGED</source>
        <translation>session DAMAGED</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>signature NOT valid: %1</source>
        <translation>signature NOT valid: %1</translation>
    </message>
    <message>
        <location filename="../../ui/browser/session_browser_archive.cpp" line="+38"/>
        <source>Push to archive</source>
        <translation>Push to archive</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Select local sessions to push first.</source>
        <translation>Select local sessions to push first.</translation>
    </message>
</context>
<context>
    <name>rb::ui::SessionTableModel</name>
    <message>
        <location filename="../../ui/browser/session_table_model.cpp" line="+73"/>
        <source>unreadable</source>
        <translation>unreadable</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>pass</source>
        <translation>pass</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>fail</source>
        <translation>fail</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>no statement</source>
        <translation>no statement</translation>
    </message>
    <message>
        <location line="+28"/>
        <source>no protocol</source>
        <translation>no protocol</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>signed (%1)</source>
        <translation>signed (%1)</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>unsigned</source>
        <translation>unsigned</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>Device</source>
        <translation>Device</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Serial</source>
        <translation>Serial</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Date</source>
        <translation>Date</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>σ, °</source>
        <translation>σ, °</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Verdict</source>
        <translation>Verdict</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Signature</source>
        <translation>Signature</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>File</source>
        <translation>File</translation>
    </message>
</context>
<context>
    <name>rb::ui::SessionView</name>
    <message>
        <location filename="../../ui/browser/session_view.cpp" line="+51"/>
        <source>linearity</source>
        <translation>linearity</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>dynamic</source>
        <translation>dynamic</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>trial</source>
        <translation>trial</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>at rest</source>
        <translation>at rest</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>other</source>
        <translation>other</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>running</source>
        <translation>running</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>completed</source>
        <translation>completed</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>interrupted</source>
        <translation>interrupted</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>failed</source>
        <translation>failed</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>frequency, Hz</source>
        <translation>frequency, Hz</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>error PSD, °²/Hz</source>
        <translation>error PSD, °²/Hz</translation>
    </message>
    <message>
        <location line="+11"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>by the rule</source>
        <translation>by the rule</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>&amp;Re-analyse</source>
        <translation>&amp;Re-analyse</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Verify</source>
        <translation>&amp;Verify</translation>
    </message>
    <message>
        <location line="+10"/>
        <source>Lag window</source>
        <translation>Lag window</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Maximum lag</source>
        <translation>Maximum lag</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>Analysis revisions (checked: on the plot)</source>
        <translation>Analysis revisions (checked: on the plot)</translation>
    </message>
    <message>
        <location line="+39"/>
        <source>Reading %1…</source>
        <translation>Reading %1…</translation>
    </message>
    <message>
        <location line="+41"/>
        <source>Open session</source>
        <translation>Open session</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>rev. %1: σ = %2°, %3, %4 — %5</source>
        <translation>rev. %1: σ = %2°, %3, %4 — %5</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>first analysis</source>
        <translation>first analysis</translation>
    </message>
    <message>
        <location line="+37"/>
        <source>rev. %1: σ %2°</source>
        <translation>rev. %1: σ %2°</translation>
    </message>
    <message>
        <location line="+14"/>
        <source>serial %1</source>
        <translation>serial %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>firmware %1</source>
        <translation>firmware %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>operator %1</source>
        <translation>operator %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>customer %1</source>
        <translation>customer %1</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>lab %1</source>
        <translation>lab %1</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 m</source>
        <translation>%1 m</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>not given</source>
        <translation>not given</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Lever arm (height above the roll axis): on the stand %1, on the ship %2</source>
        <translation>Lever arm (height above the roll axis): on the stand %1, on the ship %2</translation>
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
        <translation>Created %1 with RollBench %2 (%3)</translation>
    </message>
    <message>
        <location line="+21"/>
        <source>Runs</source>
        <translation>Runs</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Interrupted, failed or unfinished attempts</source>
        <translation>Interrupted, failed or unfinished attempts</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>σ = %1° (95 % CI %2–%3°), bias %4°, revision %5</source>
        <translation>σ = %1° (95 % CI %2–%3°), bias %4°, revision %5</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>No dynamic result stored.</source>
        <translation>No dynamic result stored.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Integrity: no problem found on opening.</source>
        <translation>Integrity: no problem found on opening.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Integrity: %1 problem(s) found.</source>
        <translation>Integrity: %1 problem(s) found.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Protocol %1 issued %2 — %3</source>
        <translation>Protocol %1 issued %2 — %3</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>signed by %1</source>
        <translation>signed by %1</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>unsigned</source>
        <translation>unsigned</translation>
    </message>
    <message>
        <location filename="../../ui/browser/session_view_actions.cpp" line="+11"/>
        <location line="+39"/>
        <source>Re-analyse</source>
        <translation>Re-analyse</translation>
    </message>
    <message>
        <location line="-39"/>
        <source>The session has no dynamic run to re-analyse.</source>
        <translation>The session has no dynamic run to re-analyse.</translation>
    </message>
    <message>
        <location line="+9"/>
        <source>QA re-analysis: %1 window, M %2 s</source>
        <translation>QA re-analysis: %1 window, M %2 s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>QA re-analysis: %1 window, M by the rule</source>
        <translation>QA re-analysis: %1 window, M by the rule</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Re-analysing…</source>
        <translation>Re-analysing…</translation>
    </message>
    <message>
        <location line="+19"/>
        <source>Revision %1: σ = %2°</source>
        <translation>Revision %1: σ = %2°</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Session verified: chunks, audit chain and seal are intact.</source>
        <translation>Session verified: chunks, audit chain and seal are intact.</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Session damaged:
%1</source>
        <translation>Session damaged:
%1</translation>
    </message>
</context>
<context>
    <name>rb::ui::SettingsForm</name>
    <message>
        <location filename="../../ui/common/settings_form.cpp" line="+48"/>
        <source>(from the preset)</source>
        <translation>(from the preset)</translation>
    </message>
    <message>
        <location line="+22"/>
        <source>from the preset</source>
        <translation>from the preset</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>%1, %2:</source>
        <translation>%1, %2:</translation>
    </message>
    <message>
        <location line="+26"/>
        <source>Developer settings</source>
        <translation>Developer settings</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>%1 is empty: enter a number.</source>
        <translation>%1 is empty: enter a number.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1: &quot;%2&quot; is not a number.</source>
        <translation>%1: &quot;%2&quot; is not a number.</translation>
    </message>
</context>
<context>
    <name>rb::ui::SetupPage</name>
    <message>
        <location filename="../../ui/wizard/setup_page.cpp" line="+39"/>
        <source>Test setup</source>
        <translation>Test setup</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The device under test, who tests it for whom, the conditions, and where the stand and the sensor are connected. Fields marked * are required.</source>
        <translation>The device under test, who tests it for whom, the conditions, and where the stand and the sensor are connected. Fields marked * are required.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Device under test</source>
        <translation>Device under test</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>electronic inclinometer</source>
        <translation>electronic inclinometer</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>MEMS gyro vertical</source>
        <translation>MEMS gyro vertical</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>magnetic compass</source>
        <translation>magnetic compass</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>inertial measurement unit</source>
        <translation>inertial measurement unit</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>no visible damage</source>
        <translation>no visible damage</translation>
    </message>
    <message>
        <location line="+4"/>
        <location line="+6"/>
        <location line="+2"/>
        <source>not specified</source>
        <translation>not specified</translation>
    </message>
    <message>
        <location line="-7"/>
        <location line="+1"/>
        <location line="+92"/>
        <location line="+2"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location line="-87"/>
        <source>Model</source>
        <translation>Model</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Serial number</source>
        <translation>Serial number</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Type</source>
        <translation>Type</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Firmware</source>
        <translation>Firmware</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Manufacturer</source>
        <translation>Manufacturer</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Condition on receipt</source>
        <translation>Condition on receipt</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Specified σ limit</source>
        <translation>Specified σ limit</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Working band</source>
        <translation>Working band</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Operator, customer and conditions</source>
        <translation>Operator, customer and conditions</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Operator</source>
        <translation>Operator</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Customer</source>
        <translation>Customer</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Customer address</source>
        <translation>Customer address</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Temperature</source>
        <translation>Temperature</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Humidity</source>
        <translation>Humidity</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Notes</source>
        <translation>Notes</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Stand, sensor and session</source>
        <translation>Stand, sensor and session</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Dynamic error (the paper&apos;s method)</source>
        <translation>Dynamic error (the paper&apos;s method)</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>IMO MSC.363(92) inclinometer (imo-msc363)</source>
        <translation>IMO MSC.363(92) inclinometer (imo-msc363)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Test type</source>
        <translation>Test type</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>&quot;sim&quot; is the built-in simulated stand; else a serial port</source>
        <translation>&quot;sim&quot; is the built-in simulated stand; else a serial port</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>&quot;sim&quot; is the built-in simulated sensor; else a serial port</source>
        <translation>&quot;sim&quot; is the built-in simulated sensor; else a serial port</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Simulators only: device time runs this much faster</source>
        <translation>Simulators only: device time runs this much faster</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stand settings…</source>
        <translation>Stand settings…</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor settings…</source>
        <translation>Sensor settings…</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>&amp;Test connection</source>
        <translation>&amp;Test connection</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>Session folder</source>
        <translation>Session folder</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Stand</source>
        <translation>Stand</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Sensor</source>
        <translation>Sensor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor format</source>
        <translation>Sensor format</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Simulated sensor</source>
        <translation>Simulated sensor</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Sensor rate</source>
        <translation>Sensor rate</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Stand feedback rate</source>
        <translation>Stand feedback rate</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Time compression</source>
        <translation>Time compression</translation>
    </message>
    <message>
        <location line="+12"/>
        <source>demo</source>
        <translation>demo</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Demo operator</source>
        <translation>Demo operator</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Demo customer</source>
        <translation>Demo customer</translation>
    </message>
    <message>
        <location line="+54"/>
        <source>simulated stand</source>
        <translation>simulated stand</translation>
    </message>
    <message>
        <location line="+46"/>
        <source>The working band&apos;s upper edge must lie above its lower edge.</source>
        <translation>The working band&apos;s upper edge must lie above its lower edge.</translation>
    </message>
    <message>
        <location line="+15"/>
        <source>Another test is still open; finish or cancel it first.</source>
        <translation>Another test is still open; finish or cancel it first.</translation>
    </message>
    <message>
        <location line="+3"/>
        <location line="+24"/>
        <source>Session file</source>
        <translation>Session file</translation>
    </message>
    <message>
        <location line="-21"/>
        <source>Cannot create the folder %1.</source>
        <translation>Cannot create the folder %1.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>Creating the session file…</source>
        <translation>Creating the session file…</translation>
    </message>
    <message>
        <location filename="../../ui/wizard/setup_page_devices.cpp" line="+17"/>
        <source>Connecting…</source>
        <translation>Connecting…</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Connected.</source>
        <translation>Connected.</translation>
    </message>
    <message>
        <location line="+0"/>
        <location line="+6"/>
        <source>Not connected.</source>
        <translation>Not connected.</translation>
    </message>
    <message>
        <location line="-2"/>
        <source>Test connection</source>
        <translation>Test connection</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>Device settings</source>
        <translation>Device settings</translation>
    </message>
    <message>
        <location line="+13"/>
        <source>Stand settings</source>
        <translation>Stand settings</translation>
    </message>
    <message>
        <location line="+0"/>
        <source>Sensor settings</source>
        <translation>Sensor settings</translation>
    </message>
</context>
<context>
    <name>rb::ui::StandLimitsBox</name>
    <message>
        <location filename="../../ui/wizard/stand_limits_box.cpp" line="+12"/>
        <source>Stand limits</source>
        <translation>Stand limits</translation>
    </message>
    <message>
        <location line="+5"/>
        <source> °/s</source>
        <translation> °/s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source> °/s²</source>
        <translation> °/s²</translation>
    </message>
    <message>
        <location line="+2"/>
        <location line="+1"/>
        <source> Hz</source>
        <translation> Hz</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Angle</source>
        <translation>Angle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Rate</source>
        <translation>Rate</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Acceleration</source>
        <translation>Acceleration</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>Band</source>
        <translation>Band</translation>
    </message>
</context>
<context>
    <name>rb::ui::StripChart</name>
    <message>
        <location filename="../../ui/plots/strip_chart.cpp" line="+14"/>
        <source>time, s</source>
        <translation>time, s</translation>
    </message>
</context>
<context>
    <name>rb::ui::TestWizard</name>
    <message>
        <location filename="../../ui/wizard/test_wizard.cpp" line="+27"/>
        <source>New test</source>
        <translation>New test</translation>
    </message>
    <message>
        <location line="+36"/>
        <source>Test stopped</source>
        <translation>Test stopped</translation>
    </message>
    <message>
        <location line="+11"/>
        <source>the test&apos;s window was closed</source>
        <translation>the test&apos;s window was closed</translation>
    </message>
    <message>
        <location line="+44"/>
        <source>The stand ramps down under control and the session keeps what was recorded.</source>
        <translation>The stand ramps down under control and the session keeps what was recorded.</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>A run of the stand is live. Stop it and go back? %1</source>
        <translation>A run of the stand is live. Stop it and go back? %1</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>A run of the stand is live. Stop it and cancel the test? %1</source>
        <translation>A run of the stand is live. Stop it and cancel the test? %1</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>A run of the stand is live. Stop it and close RollBench? %1</source>
        <translation>A run of the stand is live. Stop it and close RollBench? %1</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>stopped by the operator (go back)</source>
        <translation>stopped by the operator (go back)</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>stopped by the operator (cancel the test)</source>
        <translation>stopped by the operator (cancel the test)</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>stopped by the operator (close RollBench)</source>
        <translation>stopped by the operator (close RollBench)</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>Stop the run</source>
        <translation>Stop the run</translation>
    </message>
</context>
<context>
    <name>rb::ui::TransferView</name>
    <message>
        <location filename="../../ui/plots/transfer_view.cpp" line="+16"/>
        <location line="+6"/>
        <source>frequency, Hz</source>
        <translation>frequency, Hz</translation>
    </message>
    <message>
        <location line="-6"/>
        <source>|H|, γ²</source>
        <translation>|H|, γ²</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>gain |H|</source>
        <translation>gain |H|</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>coherence γ²</source>
        <translation>coherence γ²</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>phase of H, °</source>
        <translation>phase of H, °</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>phase</source>
        <translation>phase</translation>
    </message>
</context>
<context>
    <name>rb::ui::UserMessage</name>
    <message>
        <location filename="../../ui/common/user_message.cpp" line="+19"/>
        <source>The program&apos;s peak angle is %1 times the stand&apos;s angle limit (%2 dB over).</source>
        <translation>The program&apos;s peak angle is %1 times the stand&apos;s angle limit (%2 dB over).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The program&apos;s peak rate is %1 times the stand&apos;s rate limit (%2 dB over).</source>
        <translation>The program&apos;s peak rate is %1 times the stand&apos;s rate limit (%2 dB over).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The program&apos;s peak acceleration is %1 times the stand&apos;s acceleration limit (%2 dB over).</source>
        <translation>The program&apos;s peak acceleration is %1 times the stand&apos;s acceleration limit (%2 dB over).</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>%1 Scaling the amplitudes down is not allowed: raise the stand&apos;s limits or allow scaling.</source>
        <translation>%1 Scaling the amplitudes down is not allowed: raise the stand&apos;s limits or allow scaling.</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>%1 Scaling may take off at most %2 dB: the target is beyond this stand.</source>
        <translation>%1 Scaling may take off at most %2 dB: the target is beyond this stand.</translation>
    </message>
</context>
<context>
    <name>rb::ui::VerdictBanner</name>
    <message>
        <location filename="../../ui/common/verdict_banner.cpp" line="+16"/>
        <source>guarded acceptance, w = U</source>
        <translation>guarded acceptance, w = U</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>simple acceptance, w = 0</source>
        <translation>simple acceptance, w = 0</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>σ = %1° with U = %2° is within the tolerance T = %3° (%4).</source>
        <translation>σ = %1° with U = %2° is within the tolerance T = %3° (%4).</translation>
    </message>
    <message>
        <location line="+3"/>
        <source>σ = %1° with U = %2° exceeds the tolerance T = %3° (%4).</source>
        <translation>σ = %1° with U = %2° exceeds the tolerance T = %3° (%4).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>The tolerance T = %3° lies within σ ± U = %1° ± %2° (%4).</source>
        <translation>The tolerance T = %3° lies within σ ± U = %1° ± %2° (%4).</translation>
    </message>
    <message>
        <location line="+5"/>
        <source>Heel angle</source>
        <translation>Heel angle</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll period</source>
        <translation>Roll period</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>Roll amplitude to port</source>
        <translation>Roll amplitude to port</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>Roll amplitude to starboard</source>
        <translation>Roll amplitude to starboard</translation>
    </message>
    <message>
        <location line="+4"/>
        <source> s</source>
        <translation> s</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>%1 fails: error %2 against the limit %3 (U = %4).</source>
        <translation>%1 fails: error %2 against the limit %3 (U = %4).</translation>
    </message>
    <message>
        <location line="+1"/>
        <source>%1: no statement, error %2 against the limit %3 (U = %4).</source>
        <translation>%1: no statement, error %2 against the limit %3 (U = %4).</translation>
    </message>
    <message>
        <location line="+8"/>
        <source>The %1 criteria could not be evaluated: %2</source>
        <translation>The %1 criteria could not be evaluated: %2</translation>
    </message>
    <message>
        <location line="+6"/>
        <source>Every %1 criterion passes: heel angle, roll period, roll amplitudes.</source>
        <translation>Every %1 criterion passes: heel angle, roll period, roll amplitudes.</translation>
    </message>
    <message>
        <location line="+29"/>
        <source>PASS</source>
        <translation>PASS</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>FAIL</source>
        <translation>FAIL</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>NO STATEMENT</source>
        <translation>NO STATEMENT</translation>
    </message>
    <message>
        <location line="+7"/>
        <source>The session file failed its integrity check.</source>
        <translation>The session file failed its integrity check.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No dynamic-error result is recorded.</source>
        <translation>No dynamic-error result is recorded.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The linearity stage failed: the channel is not linear.</source>
        <translation>The linearity stage failed: the channel is not linear.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>The dynamic run did not complete.</source>
        <translation>The dynamic run did not complete.</translation>
    </message>
    <message>
        <location line="+2"/>
        <source>No tolerance is specified for the item.</source>
        <translation>No tolerance is specified for the item.</translation>
    </message>
    <message>
        <location line="+4"/>
        <source>No linearity stage is recorded.</source>
        <translation>No linearity stage is recorded.</translation>
    </message>
</context>
<context>
    <name>rb::ui::WizardPage</name>
    <message>
        <location filename="../../ui/wizard/wizard_page.cpp" line="+71"/>
        <source>Required</source>
        <translation>Required</translation>
    </message>
    <message>
        <location line="+32"/>
        <source>Please fill in the required fields: %1.</source>
        <translation>Please fill in the required fields: %1.</translation>
    </message>
</context>
</TS>
