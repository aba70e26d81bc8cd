<a>a & b</a>
