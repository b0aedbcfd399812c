<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.rollbench.RollBench</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>LicenseRef-proprietary</project_license>
  <name>RollBench</name>
  <summary>Dynamic error of navigation sensors under ship motion</summary>
  <summary xml:lang="ru">Динамическая погрешность навигационных датчиков при качке</summary>
  <description>
    <p>RollBench drives a roll stand with the spectrum of a real ship's roll, records the
      stand's reference angle and the sensor's output on one clock, and reports the sensor's
      error correlation function, error power spectral density and RMS with its confidence
      interval in a signed test protocol.</p>
    <p>A wizard guides the lab engineer through setup, operating conditions, stand program,
      linearity, recording, results and protocol; QA reviews and re-analyses saved sessions.</p>
  </description>
  <launchable type="desktop-id">rollbench.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <provides>
    <binary>rollbench</binary>
    <binary>rollbench-cli</binary>
  </provides>
  <content_rating type="oars-1.1"/>
</component>
