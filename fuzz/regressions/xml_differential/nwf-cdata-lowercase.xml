<a><![cdata[x]]></a>
