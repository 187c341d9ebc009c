apiVersion: v1
kind: Service
metadata:
  name: nullpath
  labels:
    app.kubernetes.io/name: nullpath
spec:
  selector:
    app.kubernetes.io/name: nullpath
  ports:
    - name: http
      port: 80
      targetPort: http
