<a>a < b</a>
