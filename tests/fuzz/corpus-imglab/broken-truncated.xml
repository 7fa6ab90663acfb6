<?xml version='1.0' encoding='ISO-8859-1'?>
<?xml-stylesheet type='text/xsl' href='image_metadata_stylesheet.xsl'?>
<dataset>
<name>Every field</name>
<comment>written by dlib 19.24</comment>
<images>
  <image file='images/frame_0001.png' width='640' height='480'>
    <box top='20' left='10' width='50' height='22' difficult='1' truncated='1' occluded='1' ignore='1' angle='-0.785398' age='31' gende