<a>café</a>
