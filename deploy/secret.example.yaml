# An example only: create the real Secret out of band, e.g.
#   kubectl create secret generic nullpath --from-literal=token=$(openssl rand -hex 32) \
#     --from-literal=database-url=postgres://nullpath:PASSWORD@postgres:5432/nullpath
apiVersion: v1
kind: Secret
metadata:
  name: nullpath
type: Opaque
stringData:
  token: change-me
  database-url: postgres://nullpath:change-me@postgres:5432/nullpath
