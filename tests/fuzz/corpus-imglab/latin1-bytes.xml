<?xml version='1.0' encoding='ISO-8859-1'?>
<?xml-stylesheet type='text/xsl' href='image_metadata_stylesheet.xsl'?>
<dataset>
<name>Café Latin-1</name>
<comment>bytes as ISO-8859-1, not UTF-8</comment>
<images>
  <image file='fréquence/été.png'>
    <box top='1' left='2' width='3' height='4'>
      <label>déjà</label>
    </box>
  </image>
</images>
</dataset>