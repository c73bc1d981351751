plan:
-