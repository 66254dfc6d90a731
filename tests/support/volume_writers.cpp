// Writers of test volumes in NRRD, NIfTI-1, MetaImage, INRIMAGE-4 and DICOM.
#include "support/volume_writers.h"

#include "support/test_files.h"

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <glm/gtc/quaternion.hpp>

#include <gdcmAttribute.h>
#include <gdcmImageWriter.h>
#include <zlib.h>

namespace platefit::test {

namespace {

template <class T> void put(std::vector<char>& out, double value, bool bigEndian)
{
    double lo = double(std::numeric_limits<T>::lowest()), hi = double(std::numeric_limits<T>::max());
    const T stored = std::is_integral_v<T> ? T(std::clamp(std::round(value), lo, hi)) : T(value);
    char bytes[sizeof(T)];
    std::memcpy(bytes, &stored, sizeof(T));
    if (bigEndian != (std::endian::native == std::endian::big)) {
        std::reverse(bytes, bytes + sizeof(T));
    }
    out.insert(out.end(), bytes, bytes + sizeof(T));
}

std::string nrrdTypeName(VoxelType t)
{
    switch (t) {
    case VoxelType::Int8: return "signed char";
    case VoxelType::UInt8: return "uchar";
    case VoxelType::Int16: return "short";
    case VoxelType::UInt16: return "ushort";
    case VoxelType::Int32: return "int";
    case VoxelType::UInt32: return "uint";
    case VoxelType::Float32: return "float";
    case VoxelType::Float64: return "double";
    }
    return "";
}

std::string metaTypeName(VoxelType t)
{
    const char* names[] = {"MET_CHAR", "MET_UCHAR", "MET_SHORT", "MET_USHORT",
                           "MET_INT",  "MET_UINT",  "MET_FLOAT", "MET_DOUBLE"};
    return names[int(t)];
}

std::string asText(const std::vector<char>& bytes) { return std::string(bytes.begin(), bytes.end()); }

std::string vectorText(glm::vec3 v)
{
    v += glm::vec3(0.0f); // a flipped zero is written as 0, not -0
    std::ostringstream s;
    s.precision(9);
    s << "(" << v.x << "," << v.y << "," << v.z << ")";
    return s.str();
}

} // namespace

std::vector<char> encodeVoxels(const Volume& volume, const Encoding& e)
{
    std::vector<char> out;
    out.reserve(volume.voxelCount() * voxelBytes(e.type));
    for (float v : volume.values) {
        const double stored = double(e.scale) * v + e.offset;
        switch (e.type) {
        case VoxelType::Int8: put<std::int8_t>(out, stored, e.bigEndian); break;
        case VoxelType::UInt8: put<std::uint8_t>(out, stored, e.bigEndian); break;
        case VoxelType::Int16: put<std::int16_t>(out, stored, e.bigEndian); break;
        case VoxelType::UInt16: put<std::uint16_t>(out, stored, e.bigEndian); break;
        case VoxelType::Int32: put<std::int32_t>(out, stored, e.bigEndian); break;
        case VoxelType::UInt32: put<std::uint32_t>(out, stored, e.bigEndian); break;
        case VoxelType::Float32: put<float>(out, stored, e.bigEndian); break;
        case VoxelType::Float64: put<double>(out, stored, e.bigEndian); break;
        }
    }
    return out;
}

void writeGzip(const std::filesystem::path& path, const std::string& bytes)
{
    gzFile file = gzopen(path.string().c_str(), "wb6");
    if (!file || gzwrite(file, bytes.data(), unsigned(bytes.size())) != int(bytes.size()) ||
        gzclose(file) != Z_OK) {
        throw std::runtime_error("test could not write gzip " + path.string());
    }
}

std::string zlibCompress(std::string_view data)
{
    uLongf size = compressBound(uLong(data.size()));
    std::string out(size, '\0');
    compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(data.data()),
              uLong(data.size()), 6);
    out.resize(size);
    return out;
}

Volume smallBallVolume()
{
    return sampleVolume(glm::ivec3(8, 7, 6), glm::vec3(1.0f), glm::vec3(0.0f), glm::mat3(1.0f),
                        ballField(glm::vec3(3.5f), 2.5f));
}

std::string readAll(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

glm::vec3 lpsToSpace(const std::string& space)
{
    std::string name = space;
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    if (name == "right-anterior-superior" || name == "ras") {
        return {-1.0f, -1.0f, 1.0f};
    }
    if (name == "left-anterior-superior" || name == "las") {
        return {1.0f, -1.0f, 1.0f};
    }
    return glm::vec3(1.0f);
}

void writeNrrd(const std::filesystem::path& path, const Volume& volume, const Encoding& encoding, bool gzip,
               bool detached, const std::string& space)
{
    const glm::vec3 signs = lpsToSpace(space);
    std::ostringstream h;
    h << "NRRD0004\n# written by the platefit tests\ntype: " << nrrdTypeName(encoding.type)
      << "\ndimension: 3\n";
    if (!space.empty()) {
        h << "space: " << space << "\n";
    }
    h << "sizes: " << volume.dims.x << " " << volume.dims.y << " " << volume.dims.z << "\nspace directions: ";
    for (int a = 0; a < 3; ++a) {
        h << vectorText(signs * volume.direction[a] * volume.spacing[a]) << (a < 2 ? " " : "\n");
    }
    h << "endian: " << (encoding.bigEndian ? "big" : "little") << "\nencoding: " << (gzip ? "gzip" : "raw")
      << "\nspace origin: " << vectorText(signs * volume.origin) << "\n";
    const std::vector<char> data = encodeVoxels(volume, encoding);
    if (detached) {
        const std::filesystem::path dataPath =
            path.parent_path() / (path.stem().string() + (gzip ? ".raw.gz" : ".raw"));
        h << "data file: " << dataPath.filename().string() << "\n\n";
        writeBytes(path, h.str());
        gzip ? writeGzip(dataPath, asText(data)) : writeBytes(dataPath, asText(data));
        return;
    }
    h << "\n";
    if (!gzip) {
        writeBytes(path, h.str() + asText(data));
        return;
    }
    writeBytes(path, h.str());
    gzFile file = gzopen(path.string().c_str(), "ab6");
    gzwrite(file, data.data(), unsigned(data.size()));
    gzclose(file);
}

void writeNifti(const std::filesystem::path& path, const Volume& volume, const Encoding& encoding, bool gzip,
                bool qform)
{
    std::vector<char> header(352, '\0');
    const auto at = [&](std::size_t offset, auto value) {
        std::memcpy(header.data() + offset, &value, sizeof(value));
    };
    const int codes[] = {256, 2, 4, 512, 8, 768, 16, 64};
    at(0, std::int32_t(348));
    at(40, std::int16_t(3));
    for (int a = 0; a < 3; ++a) {
        at(42 + 2 * a, std::int16_t(volume.dims[a]));
        at(80 + 4 * a, float(volume.spacing[a]));
    }
    at(48, std::int16_t(1));
    at(70, std::int16_t(codes[int(encoding.type)]));
    at(72, std::int16_t(8 * voxelBytes(encoding.type)));
    at(108, float(352.0f));
    header[123] = 2; // mm
    // NIfTI's world is RAS.
    const glm::vec3 ras = lpsToSpace("right-anterior-superior");
    const glm::mat3 toRas(glm::vec3(ras.x, 0, 0), glm::vec3(0, ras.y, 0), glm::vec3(0, 0, ras.z));
    const glm::vec3 origin = toRas * volume.origin;
    if (qform) {
        // qform = rotation * diag(1, 1, qfac): a mirrored frame is a rotation with its k axis turned round.
        glm::mat3 rotation = toRas * volume.direction;
        const float qfac = glm::determinant(rotation) < 0.0f ? -1.0f : 1.0f;
        rotation[2] *= qfac;
        glm::quat q = glm::quat_cast(rotation);
        q = q.w < 0.0f ? -q : q; // NIfTI stores b, c, d and takes a >= 0
        at(76, qfac);
        at(252, std::int16_t(1));
        at(256, q.x);
        at(260, q.y);
        at(264, q.z);
        at(268, origin.x);
        at(272, origin.y);
        at(276, origin.z);
    } else {
        at(76, float(1.0f));
        at(254, std::int16_t(2));
        const glm::mat3 linear = toRas * volume.linear();
        for (int row = 0; row < 3; ++row) {
            for (int col = 0; col < 3; ++col) {
                at(280 + 16 * row + 4 * col, float(linear[col][row]));
            }
            at(280 + 16 * row + 12, float(origin[row]));
        }
    }
    std::memcpy(header.data() + 344, "n+1\0", 4);
    const std::string bytes = asText(header) + asText(encodeVoxels(volume, encoding));
    gzip ? writeGzip(path, bytes) : writeBytes(path, bytes);
}

void writeMetaImage(const std::filesystem::path& path, const Volume& volume, const Encoding& encoding,
                    bool compressed, const std::string& anatomicalOrientation)
{
    const std::vector<char> raw = encodeVoxels(volume, encoding);
    const std::string data = compressed ? zlibCompress(asText(raw)) : asText(raw);
    const bool inlineData = path.extension() == ".mha";
    std::ostringstream h;
    h.precision(9);
    h << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = "
      << (encoding.bigEndian ? "True" : "False") << "\nCompressedData = " << (compressed ? "True" : "False")
      << "\nTransformMatrix =";
    for (int a = 0; a < 3; ++a) {
        h << " " << volume.direction[a].x << " " << volume.direction[a].y << " " << volume.direction[a].z;
    }
    h << "\nOffset = " << volume.origin.x << " " << volume.origin.y << " " << volume.origin.z << "\n"
      << (anatomicalOrientation.empty() ? "" : "AnatomicalOrientation = " + anatomicalOrientation + "\n")
      << "ElementSpacing = " << volume.spacing.x << " " << volume.spacing.y << " " << volume.spacing.z
      << "\nDimSize = " << volume.dims.x << " " << volume.dims.y << " " << volume.dims.z
      << "\nElementType = " << metaTypeName(encoding.type) << "\nElementDataFile = ";
    if (inlineData) {
        h << "LOCAL\n";
        writeBytes(path, h.str() + data);
        return;
    }
    const std::string dataName = path.stem().string() + (compressed ? ".zraw" : ".raw");
    h << dataName << "\n";
    writeBytes(path, h.str());
    writeBytes(path.parent_path() / dataName, data);
}

void writeInr(const std::filesystem::path& path, const Volume& volume, const Encoding& encoding, bool gzip)
{
    const bool isFloat = encoding.type == VoxelType::Float32 || encoding.type == VoxelType::Float64;
    const bool isSigned = encoding.type == VoxelType::Int8 || encoding.type == VoxelType::Int16 ||
                          encoding.type == VoxelType::Int32;
    std::ostringstream h;
    h << "#INRIMAGE-4#{\nXDIM=" << volume.dims.x << "\nYDIM=" << volume.dims.y << "\nZDIM=" << volume.dims.z
      << "\nVDIM=1\nTYPE="
      << (isFloat    ? "float"
          : isSigned ? "signed fixed"
                     : "unsigned fixed")
      << "\nPIXSIZE=" << 8 * voxelBytes(encoding.type)
      << " bits\nCPU=" << (encoding.bigEndian ? "sun" : "decm") << "\nVX=" << volume.spacing.x
      << "\nVY=" << volume.spacing.y << "\nVZ=" << volume.spacing.z << "\n";
    std::string header = h.str();
    header.append(256 - header.size() - 4, '\n');
    header += "##}\n";
    const std::string bytes = header + asText(encodeVoxels(volume, encoding));
    gzip ? writeGzip(path, bytes) : writeBytes(path, bytes);
}

void writeDicomSeries(const std::filesystem::path& folder, const Volume& volume, const std::string& seriesUid,
                      float slope, float intercept, const std::string& prefix)
{
    std::filesystem::create_directories(folder);
    const std::size_t sliceSize = std::size_t(volume.dims.x) * std::size_t(volume.dims.y);
    for (int k = 0; k < volume.dims.z; ++k) {
        gdcm::ImageWriter writer;
        gdcm::Image& image = writer.GetImage();
        image.SetNumberOfDimensions(2);
        image.SetDimension(0, unsigned(volume.dims.x));
        image.SetDimension(1, unsigned(volume.dims.y));
        image.SetSpacing(0, volume.spacing.x);
        image.SetSpacing(1, volume.spacing.y);
        image.SetPixelFormat(gdcm::PixelFormat::INT16);
        image.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
        const glm::vec3 position = volume.toWorld(glm::vec3(0, 0, k));
        // All six cosines at once: set one by one, GDCM loses some (an axial (1,0,0,0,1,0)
        // became (1,0,0,0,0,0), which its writer replaced by its default).
        const double cosines[6] = {volume.direction[0].x, volume.direction[0].y, volume.direction[0].z,
                                   volume.direction[1].x, volume.direction[1].y, volume.direction[1].z};
        image.SetDirectionCosines(cosines);
        for (int a = 0; a < 3; ++a) {
            image.SetOrigin(unsigned(a), position[a]);
        }
        image.SetSlope(slope);
        image.SetIntercept(intercept);
        std::vector<std::int16_t> pixels(sliceSize);
        for (std::size_t p = 0; p < sliceSize; ++p) {
            pixels[p] = std::int16_t(
                std::lround((volume.values[std::size_t(k) * sliceSize + p] - intercept) / slope));
        }
        gdcm::DataElement pixelData(gdcm::Tag(0x7fe0, 0x0010));
        pixelData.SetByteValue(reinterpret_cast<const char*>(pixels.data()), std::uint32_t(sliceSize * 2));
        image.SetDataElement(pixelData);
        gdcm::DataSet& dataSet = writer.GetFile().GetDataSet();
        gdcm::Attribute<0x0008, 0x0016> sopClass{"1.2.840.10008.5.1.4.1.1.2"}; // CT Image Storage
        gdcm::Attribute<0x0008, 0x0060> modality{"CT"};
        gdcm::Attribute<0x0020, 0x000e> series{seriesUid.c_str()};
        dataSet.Replace(sopClass.GetAsDataElement());
        dataSet.Replace(modality.GetAsDataElement());
        dataSet.Replace(series.GetAsDataElement());
        const std::filesystem::path file = folder / (prefix + std::to_string(1000 + k) + ".dcm");
        writer.SetFileName(file.string().c_str());
        if (!writer.Write()) {
            throw std::runtime_error("test could not write DICOM " + file.string());
        }
    }
}

} // namespace platefit::test
