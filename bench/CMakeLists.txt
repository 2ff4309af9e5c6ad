# Google Benchmark targets arrive with the contact geometry (issue 3).
