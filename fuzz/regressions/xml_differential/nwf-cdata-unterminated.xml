<a><![CDATA[x</a>
