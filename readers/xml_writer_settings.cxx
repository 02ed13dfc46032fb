#include "readers/xml_writer_settings.h"

#include "vtkXMLWriter.h"

namespace shellmaps {

void configure_xml_writer(vtkXMLWriter* writer, XmlCompression compression) {
  if (compression == XmlCompression::None) {  // inline: the bytes of every array in its own element
    writer->SetDataModeToBinary();
    writer->SetCompressorTypeToNone();
    return;
  }
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  switch (compression) {
    case XmlCompression::LZ4:
      writer->SetCompressorTypeToLZ4();
      writer->SetCompressionLevel(9);
      break;
    case XmlCompression::ZLib:
      writer->SetCompressorTypeToZLib();
      writer->SetCompressionLevel(1);
      break;
    case XmlCompression::None: break;
  }
}

}  // namespace shellmaps
