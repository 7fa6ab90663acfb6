<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>invalid.tandem.Tandem</id>
  <metadata_license>FSFAP</metadata_license>
  <name>Tandem</name>
  <summary>Workbench for visual leader-follower tracking of mobile robots</summary>
  <description>
    <p>
      A follower Wifibot finds a leader Wifibot in its camera image with five Haar cascades,
      turns the detection into distance and sideways offset, filters both with extended Kalman
      filters and drives to keep a set distance. Tandem embeds that whole core.
    </p>
    <p>It is where a researcher:</p>
    <ul>
      <li>validates cascades on still images, trains and evaluates them</li>
      <li>tunes the detection thresholds and the filters</li>
      <li>annotates frames</li>
      <li>compares filtered against raw measurements</li>
      <li>teleoperates the robot and watches it follow</li>
    </ul>
    <p>
      Without a robot it opens on a simulated world: a rendered leader circling, the follower
      following it through the cascades, the filters and the controller.
    </p>
  </description>
  <launchable type="desktop-id">invalid.tandem.Tandem.desktop</launchable>
  <icon type="stock">invalid.tandem.Tandem</icon>
  <categories>
    <category>Science</category>
    <category>Robotics</category>
  </categories>
  <provides>
    <binary>tandem</binary>
    <binary>tandem-cli</binary>
  </provides>
  <developer_name>Tandem Developer</developer_name>
  <content_rating type="oars-1.1"/>
</component>
