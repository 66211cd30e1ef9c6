<?xml version="1.0" encoding="UTF-8"?>
<!-- AppStream metadata of the workbench (software centres); checked by appstreamcli validate. -->
<component type="desktop-application">
  <id>org.radarworkbench.Workbench</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>GPL-3.0-or-later</project_license>
  <name>Radar Workbench</name>
  <name xml:lang="cs">Radarové pracoviště</name>
  <summary>Tune, characterize and map with an FMCW radar</summary>
  <summary xml:lang="cs">Ladění, charakterizace a mapování s radarem FMCW</summary>
  <developer_name>The radar workbench developers</developer_name>
  <description>
    <p>
      A desktop workbench for FMCW radar experiments with the IGEP Radar Lambda (24 GHz, DDS-generated
      sweeps, 12-bit ADC). Without a radar on the desk everything runs on the built-in physical simulator.
    </p>
    <ul>
      <li>Interactive lab tuning: set the sweep, ADC and processing parameters with their physical
        consequences shown as you type, and watch the IF signal, the range profile and the waterfall.</li>
      <li>Guided sensor characterization: beam pattern, range accuracy, material transmittance and
        reflectivity.</li>
      <li>Live map viewing during drives: an occupancy grid built from radar and robot pose.</li>
      <li>Command-line tools to record, export (HDF5, CSV, NumPy) and map, and the radar server
        lambda-radard.</li>
    </ul>
  </description>
  <launchable type="desktop-id">org.radarworkbench.Workbench.desktop</launchable>
  <categories>
    <category>Science</category>
    <category>Engineering</category>
  </categories>
  <keywords>
    <keyword>radar</keyword>
    <keyword>FMCW</keyword>
    <keyword>SCPI</keyword>
    <keyword>mapping</keyword>
  </keywords>
  <provides>
    <binary>radar-workbench</binary>
    <binary>lambda-radard</binary>
    <binary>radar-record</binary>
    <binary>radar-export</binary>
    <binary>radar-map</binary>
  </provides>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-15">
      <description>
        <p>First packaged release: the workbench, the radar server and the command-line tools.</p>
      </description>
    </release>
  </releases>
</component>
