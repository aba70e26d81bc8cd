<a><ext:b/></a>
