<?xml version='1.0' encoding='ISO-8859-1'?>
<dataset>
<images>
  <image file='a.png'>
    <box top='1' left='x2' width='2' height='3'/>
    <box top='1' left='2' width='-2' height='3' angle='1.5rad'/>
  </image>
  <image file='b.png'>
      <box top='0' left='0' width='10' height='10' gender='robot'><part name='p' x='1' y='2'/><part name='p' x='3' y='4'/></box>
  </image>
</images>
</dataset>
