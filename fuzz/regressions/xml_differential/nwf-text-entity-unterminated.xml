<a>&lt x</a>
