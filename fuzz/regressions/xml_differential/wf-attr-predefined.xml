<a b="&lt;&gt;&amp;&apos;&quot;"/>
