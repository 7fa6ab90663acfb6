<?xml version="1.0"?>
<dataset><images>
<image file="a.png">
  <box left="1" width="2" height="x3"/>
  <box top="1" left="2" width="-3" height="4" angle="abc" gender="it"><part x="1" y="2"/></box>
</image>
<image>