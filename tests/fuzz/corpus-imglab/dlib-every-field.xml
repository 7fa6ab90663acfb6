<?xml version='1.0' encoding='ISO-8859-1'?>
<?xml-stylesheet type='text/xsl' href='image_metadata_stylesheet.xsl'?>
<dataset>
<name>Every field</name>
<comment>written by dlib 19.24</comment>
<images>
  <image file='images/frame_0001.png' width='640' height='480'>
    <box top='20' left='10' width='50' height='22' difficult='1' truncated='1' occluded='1' ignore='1' angle='-0.785398' age='31' gender='female' pose='12.5' detection_score='0.123457'>
      <label>wifi_front</label>
      <part name='alpha' x='-3' y='7'/>
      <part name='zeta' x='30' y='25'/>
    </box>
    <box top='110' left='100' width='100' height='40' angle='1.23457e+08' gender='male' detection_score='1e-07'/>
    <box top='0' left='0' width='0' height='0'/>
    <box top='0' left='0' width='10' height='10'>
      <label>only label</label>
    </box>
  </image>
  <image file='café/été 1.jpg'>
  </image>
  <image file='/abs/path/x.png'>
  </image>
</images>
</dataset>