<a>&lt;&gt;&amp;&apos;&quot;</a>
