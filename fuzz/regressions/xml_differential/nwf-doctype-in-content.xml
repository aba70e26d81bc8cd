<a><!DOCTYPE b></a>
