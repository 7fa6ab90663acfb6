<?xml version='1.0' encoding='ISO-8859-1'?>
<?xml-stylesheet type='text/xsl' href='image_metadata_stylesheet.xsl'?>
<dataset version='2'>
<name>Extras</name>
<comment>unknown things</comment>
<source url='http://x'><camera>wifibot &amp; co</camera></source>
<images count='1'>
  <image file='a.png' camera='left'>
    <box top='1' left='2' width='3' height='4' colour='red'>
      <label>wifi_side</label>
      <part name='p' x='1' y='2' visible='0'/>
      <note lang='fr'>à revoir</note>
    </box>
    <meta><k>v</k></meta>
  </image>
</images>
</dataset>
