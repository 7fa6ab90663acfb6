<?xml version='1.0' encoding='ISO-8859-1'?>
<dataset>
<images>
  <image file='a.png'>
    <box left='1' width='2' height='3'/>
  </image>
</images>
</dataset>
